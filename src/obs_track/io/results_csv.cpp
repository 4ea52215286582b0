#include "obs_track/io/results_csv.hpp"

#include <charconv>
#include <cstring>

#include "obs_track/io/general12.hpp"

namespace obs_track::io {

void append_number(std::string& out, double value) {
  char buf[kGeneral12BufferChars];
  out.append(buf, static_cast<std::size_t>(format_general12(buf, value) - buf));
}

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string timeseries_header(const RunLabels& l) {
  std::string out = "t";
  for (const auto& n : l.state_names) out += "," + n;
  for (const auto& n : l.derived_names) out += "," + n;
  out += ",target_x,target_y,x_r,y_r,vx_r,vy_r";
  for (const auto& n : l.estimate_names) out += ",est_" + n;
  for (const auto& n : l.measurement_names) out += ",meas_" + n;
  for (const auto& n : l.input_names) out += "," + n + "_nom";
  for (const auto& n : l.input_names) out += "," + n;
  out += ",track_err,est_err,B_true,B_filter,filter_residual,inv_cond_true,inv_cond_est,inv_cond_full,filter_status,nominal_status,nominal_evaluations";
  out += ",ekf_pos_var_max,gramian_inv_cond";
  for (const auto& n : l.barrier_names)
    out += ",barrier_" + n + "_value,barrier_" + n + "_residual,barrier_" + n + "_slack,barrier_" + n + "_active";
  out += ",range_fresh,range_rejected,nis,nis_dof,nees_pos,nees,target_err,pursuit_err";
  out += '\n';
  return out;
}

namespace {

// A timeseries row is written in place: room for every field is made once (a number takes at
// most kGeneral12BufferChars bytes with format_general12's fixed-size copies), the fields are
// written at a pointer, and the string is cut to what was written. Appending field by field
// cost as much as formatting the numbers.
class RowWriter {
 public:
  explicit RowWriter(char* at) : p_(at) {}
  void number(double v) {
    *p_++ = ',';
    p_ = format_general12(p_, v);
  }
  void numbers(const Eigen::VectorXd& v) {
    for (Eigen::Index i = 0; i < v.size(); ++i) number(v[i]);
  }
  void text(const char* t, std::size_t n) {
    *p_++ = ',';
    std::memcpy(p_, t, n);
    p_ += n;
  }
  void integer(long v) {
    *p_++ = ',';
    p_ = std::to_chars(p_, p_ + 24, v).ptr;
  }
  void byte(char c) { *p_++ = c; }
  char* end() const { return p_; }

 private:
  char* p_;
};

}  // namespace

void append_timeseries_row(std::string& out, const SampleRecord& s) {
  const char* filter_status = to_string(s.filter_status);
  const char* nominal_status = to_string(s.nominal_solve.status);
  const std::size_t filter_chars = std::strlen(filter_status), nominal_chars = std::strlen(nominal_status);
  const std::size_t numbers = 1 + 6 + 8 + 2 + 3 * s.barriers.size() + 5 +
                              static_cast<std::size_t>(s.true_state.size() + s.derived.size() + s.estimate.size() +
                                                       s.measurement.size() + s.u_nominal.size() + s.u.size());
  const std::size_t room = numbers * (1 + kGeneral12BufferChars) + filter_chars + nominal_chars + 2 + 3 * (1 + 24) +
                           2 * s.barriers.size() + 2 + 1;
  const std::size_t start = out.size();
  out.resize(start + room);
  RowWriter w(format_general12(out.data() + start, s.t));  // the first field, with no comma before it
  w.numbers(s.true_state);
  w.numbers(s.derived);
  for (double v : {s.target_position.x(), s.target_position.y(), s.true_relative.x(), s.true_relative.y(),
                   s.true_relative_velocity.x(), s.true_relative_velocity.y()})
    w.number(v);
  w.numbers(s.estimate);
  w.numbers(s.measurement);
  w.numbers(s.u_nominal);
  w.numbers(s.u);
  for (double v : {s.true_relative.norm(), s.est_err(), s.barrier_true,
                   s.barrier_filter, s.filter_residual, s.inv_cond_true, s.inv_cond_estimate, s.inv_cond_full})
    w.number(v);
  w.text(filter_status, filter_chars);
  w.text(nominal_status, nominal_chars);
  w.integer(s.nominal_solve.evaluations);
  w.number(s.ekf_pos_var_max);
  w.number(s.gramian_inv_cond);
  for (const BarrierReport& b : s.barriers) {
    w.number(b.value);
    w.number(b.residual);
    w.number(b.slack);
    w.text(b.active ? "1" : "0", 1);
  }
  w.text(s.range_fresh ? "1" : "0", 1);
  w.integer(s.range_rejected);
  w.number(s.nis);
  w.integer(s.nis_dof);
  for (double v : {s.nees_position, s.nees, s.target_err, s.pursuit_err}) w.number(v);
  w.byte('\n');
  out.resize(static_cast<std::size_t>(w.end() - out.data()));
}

std::string timeseries_csv(const RunRecord& r) {
  std::string out = timeseries_header(r.labels);
  out.reserve(out.size() + r.samples.size() * 420);
  for (const SampleRecord& s : r.samples) append_timeseries_row(out, s);
  return out;
}

std::string summary_csv_header() {
  std::string out = "scenario,vehicle,controller,filter,feedback,seed";
  for (const MetricColumn& c : metric_columns()) out += std::string(",") + c.name;
  return out + '\n';
}

std::string summary_csv_line(const SummaryRow& row) {
  std::string out = csv_field(row.scenario) + ',' + row.labels.vehicle + ',' + row.labels.controller + ',' +
                    row.labels.filter + ',' + row.labels.feedback + ',' + std::to_string(row.seed);
  for (const MetricColumn& c : metric_columns()) {
    out += ',';
    append_number(out, c.of(row.metrics));
  }
  return out + '\n';
}

}  // namespace obs_track::io
