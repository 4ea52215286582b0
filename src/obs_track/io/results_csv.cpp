#include "obs_track/io/results_csv.hpp"

#include <charconv>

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

namespace {

void append_row(std::string& out, std::initializer_list<double> values) {
  for (double v : values) {
    out += ',';
    append_number(out, v);
  }
}

void append_vector(std::string& out, const Eigen::VectorXd& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    out += ',';
    append_number(out, v[i]);
  }
}

}  // namespace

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
  out += '\n';
  return out;
}

void append_timeseries_row(std::string& out, const SampleRecord& s) {
  append_number(out, s.t);
  append_vector(out, s.true_state);
  append_vector(out, s.derived);
  append_row(out, {s.target_position.x(), s.target_position.y(), s.true_relative.x(), s.true_relative.y(),
                   s.true_relative_velocity.x(), s.true_relative_velocity.y()});
  append_vector(out, s.estimate);
  append_vector(out, s.measurement);
  append_vector(out, s.u_nominal);
  append_vector(out, s.u);
  append_row(out, {s.true_relative.norm(), (s.estimated_relative - s.true_relative).norm(), s.barrier_true,
                   s.barrier_filter, s.filter_residual, s.inv_cond_true, s.inv_cond_estimate, s.inv_cond_full});
  out += ',';
  out += to_string(s.filter_status);
  out += ',';
  out += to_string(s.nominal_solve.status);
  out += ',';
  char buf[16];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, s.nominal_solve.evaluations);
  out.append(buf, static_cast<std::size_t>(r.ptr - buf));
  append_row(out, {s.ekf_pos_var_max, s.gramian_inv_cond});
  for (const BarrierReport& b : s.barriers) {
    append_row(out, {b.value, b.residual, b.slack});
    out += b.active ? ",1" : ",0";
  }
  out += '\n';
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
    append_number(out, row.metrics.*(c.member));
  }
  return out + '\n';
}

}  // namespace obs_track::io
