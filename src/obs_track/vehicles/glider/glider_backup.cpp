#include "obs_track/vehicles/glider/glider_backup.hpp"

#include <cmath>

#include "obs_track/vehicles/glider/glider_layout.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"
#include "obs_track/vehicles/glider/glider_model.hpp"

namespace obs_track {

namespace {

class GliderBackup final : public BackupModel {
 public:
  GliderBackup(const GliderParams& p, const Feedback& fb, BackupLaw law) : p_(p), law_(law) {
    using Index = GliderFeedbackIndex;
    const Eigen::VectorXd& s = fb.state;
    GliderState g;
    g.position = Eigen::Vector3d(s[Index::x_r], s[Index::y_r], s[Index::depth] - fb.target.depth);
    g.rotation = rotation_from_euler(s[Index::roll], s[Index::pitch], s[Index::yaw]);
    g.velocity = s.segment<3>(Index::v1);
    g.rate = s.segment<3>(Index::w1);
    x0_.resize(kGliderStateSize);
    pack_glider_state(g, x0_.data());
  }
  Eigen::VectorXd initial_state() const override { return x0_; }
  Eigen::Index inputs() const override { return GliderInputIndex::size; }
  void derivative(const Eigen::VectorXd& x, const Eigen::VectorXd& u, Eigen::VectorXd& dx) const override {
    dx.resize(kGliderStateSize);
    glider_derivative(p_, x.data(), GliderInput{u[GliderInputIndex::m0], u[GliderInputIndex::rp1], u[GliderInputIndex::delta]},
                      dx.data());
  }
  void backup_input(const Eigen::VectorXd& x, const Eigen::Vector3d& relative, const Eigen::Vector3d& target_velocity,
                    double /*step*/, Eigen::VectorXd& u) const override {
    u.resize(GliderInputIndex::size);
    // Inertial velocity R v (R row-major at x[3..11], v at x[12..14]).
    const Eigen::Vector3d v(x[12], x[13], x[14]);
    const Eigen::Vector3d vi(x[3] * v[0] + x[4] * v[1] + x[5] * v[2], x[6] * v[0] + x[7] * v[1] + x[8] * v[2],
                             x[9] * v[0] + x[10] * v[1] + x[11] * v[2]);
    double buoyancy = 0.0, tail = 0.0;
    if (law_ == BackupLaw::brake) {
      buoyancy = -backup_sat(vi.z() / 0.02);
    } else if (law_ == BackupLaw::match) {
      buoyancy = backup_sat(relative.z() / 0.25);
      // The tail turning the horizontal velocity onto the target's course.
      const double vh = std::hypot(vi.x(), vi.y()), vt = std::hypot(target_velocity.x(), target_velocity.y());
      if (vh > 0.0 && vt > 0.0)
        tail = backup_sat((vi.x() * target_velocity.y() - vi.y() * target_velocity.x()) / (vh * vt) / 0.25);
    } else {
      buoyancy = backup_sat(relative.z() / 0.25);
      const double qx = -relative.x(), qy = -relative.y();
      const double q = std::hypot(qx, qy), vh = std::hypot(vi.x(), vi.y());
      if (q > 0.0 && vh > 0.0) tail = -backup_sat((vi.x() * qy - vi.y() * qx) / (q * vh) / 0.25);
    }
    u[GliderInputIndex::m0] = p_.m0_max * buoyancy;
    u[GliderInputIndex::rp1] = p_.rp1_max * buoyancy;
    u[GliderInputIndex::delta] = p_.delta_max * tail;
  }
  std::vector<Eigen::Index> curved_inputs() const override { return {GliderInputIndex::delta}; }

 private:
  GliderParams p_;
  BackupLaw law_;
  Eigen::VectorXd x0_;
};

}  // namespace

std::unique_ptr<BackupModel> glider_backup_model(const GliderParams& params, const Feedback& feedback, BackupLaw law) {
  return std::make_unique<GliderBackup>(params, feedback, law);
}

}  // namespace obs_track
