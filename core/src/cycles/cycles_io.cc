// The cycles sidecar (docs/formats.md "cycles file"): plain JSON, matrices as
// arrays of rows, small enough (L x d per array) that a .bin is not worth it.
#include <algorithm>
#include <nlohmann/json.hpp>

#include "base/json_format.h"
#include "base/json_int.h"
#include "keyanim/base/file_util.h"
#include "keyanim/cycles/cycles.h"

namespace keyanim {
namespace {

using nlohmann::json;
constexpr const char* kFormat = "keyanim-cycles";
constexpr int kVersion = 1;

json Rows(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    json row = json::array();
    for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(m(r, c));
    rows.push_back(std::move(row));
  }
  return rows;
}

json Vec(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

// Throws json exceptions on a malformed array; the caller turns them into DataLoss.
// Every row's length is checked against `cols` (which comes from the file's
// num_dims) before the matrix is allocated, so the allocation is bounded by
// the values actually in the file.
Eigen::MatrixXd ToMatrix(const json& rows, Eigen::Index cols) {
  if (!rows.is_array()) throw std::runtime_error("a matrix that is not an array of rows");
  for (size_t r = 0; r < rows.size(); ++r)
    if (!rows[r].is_array() || static_cast<Eigen::Index>(rows[r].size()) != cols)
      throw std::runtime_error("a row of " + std::to_string(rows[r].size()) + " values, expected " +
                               std::to_string(cols));
  Eigen::MatrixXd m(static_cast<Eigen::Index>(rows.size()), std::max<Eigen::Index>(cols, 0));
  for (size_t r = 0; r < rows.size(); ++r)
    for (Eigen::Index c = 0; c < cols; ++c) m(r, c) = rows[r][c].get<double>();
  return m;
}

Eigen::VectorXd ToVector(const json& a) {
  const std::vector<double> v = a.get<std::vector<double>>();
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

// The analysis's keys (shared by the top level and "parameters").
json AnalysisJson(const CycleAnalysis& a) {
  json cycles = json::array();
  for (const auto& c : a.cycles) cycles.push_back(Rows(c));
  return {
      {"num_frames", a.num_frames},
      {"num_dims", a.num_dims},
      {"fps", a.fps},
      {"period_frames", a.period.period},
      {"period_seconds", a.period_seconds()},
      {"period_lag", a.period.lag},
      {"difference", Vec(a.period.difference)},
      {"starts", a.starts},
      {"ends", a.ends},
      {"length", a.length},
      {"cycles", cycles},
      {"mean", Rows(a.mean)},
      {"stddev", Rows(a.stddev)},
      {"velocity_mean", Rows(a.velocity_mean)},
      {"velocity_stddev", Rows(a.velocity_stddev)},
      {"position_residual_cov", Rows(a.position_residual_cov)},
      {"velocity_residual_cov", Rows(a.velocity_residual_cov)},
      {"dynamics",
       {{"a", Rows(a.dynamics.a)},
        {"b", Vec(a.dynamics.b)},
        {"noise_cov", Rows(a.dynamics.noise_cov)},
        {"r2", a.dynamics.r2},
        {"num_pairs", a.dynamics.num_pairs}}},
  };
}

// Throws json exceptions (or runtime_error) on a malformed block.
CycleAnalysis ParseAnalysis(const json& j) {
  CycleAnalysis a;
  a.num_frames = internal::JsonInt(j.at("num_frames"), "num_frames", 0);
  a.num_dims = internal::JsonInt(j.at("num_dims"), "num_dims", 0);
  a.fps = j.at("fps").get<double>();
  a.period.period = j.at("period_frames").get<double>();
  a.period.lag = internal::JsonInt(j.at("period_lag"), "period_lag");
  a.period.difference = ToVector(j.at("difference"));
  a.starts = internal::JsonIntArray(j.at("starts"), "starts");
  a.ends = j.at("ends").get<std::vector<double>>();
  a.length = internal::JsonInt(j.at("length"), "length");
  const Eigen::Index d = a.num_dims;
  for (const auto& c : j.at("cycles")) a.cycles.push_back(ToMatrix(c, d));
  a.mean = ToMatrix(j.at("mean"), d);
  a.stddev = ToMatrix(j.at("stddev"), d);
  a.velocity_mean = ToMatrix(j.at("velocity_mean"), d);
  a.velocity_stddev = ToMatrix(j.at("velocity_stddev"), d);
  a.position_residual_cov = ToMatrix(j.at("position_residual_cov"), d);
  a.velocity_residual_cov = ToMatrix(j.at("velocity_residual_cov"), d);
  const json& dyn = j.at("dynamics");
  a.dynamics.a = ToMatrix(dyn.at("a"), d);
  a.dynamics.b = ToVector(dyn.at("b"));
  a.dynamics.noise_cov = ToMatrix(dyn.at("noise_cov"), d);
  a.dynamics.r2 = dyn.at("r2").get<double>();
  a.dynamics.num_pairs = internal::JsonInt(dyn.at("num_pairs"), "num_pairs");
  return a;
}

Status CheckAnalysis(const CycleAnalysis& a, const std::string& path, const std::string& what) {
  if (a.length < 2 || a.mean.rows() != a.length || a.cycles.empty() ||
      a.ends.size() != a.cycles.size() || a.starts.size() < a.cycles.size())
    return DataLoss(path + ": inconsistent cycles file" + what + " (length, cycles, starts)");
  for (const auto& c : a.cycles)
    if (c.rows() != a.length)
      return DataLoss(path + ": a cycle's length differs from 'length'" + what);
  return Status::Ok();
}

}  // namespace

std::string CyclesPath(const std::string& model_path) { return model_path + ".cycles.json"; }

std::string CyclesToJson(const CycleAnalysis& a, const std::string& model_path,
                         const ParameterCycles* parameters) {
  json j = {{"format", kFormat}, {"version", kVersion}, {"model", model_path}};
  j.update(AnalysisJson(a));
  if (parameters) {
    json p = {{"source", parameters->source}, {"columns", parameters->columns}};
    p.update(AnalysisJson(parameters->analysis));
    j["parameters"] = std::move(p);
  }
  return j.dump(1);
}

Status SaveCycles(const std::string& path, const CycleAnalysis& a, const std::string& model_path,
                  const ParameterCycles* parameters) {
  return WriteFileAtomic(path, CyclesToJson(a, model_path, parameters) + "\n");
}

Result<CycleFile> LoadCycleFile(const std::string& path) {
  KEYANIM_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  CycleFile f;
  try {
    const json j = json::parse(text);
    if (!internal::HasJsonFormat(j, kFormat))
      return DataLoss(path + ": not a keyanim cycles file (format is not \"keyanim-cycles\")");
    if (!j.contains("version") || internal::JsonInt(j.at("version"), "version") != kVersion)
      return DataLoss(path + ": unsupported cycles file version");
    f.pcs = ParseAnalysis(j);
    if (j.contains("parameters")) {
      const json& p = j.at("parameters");
      f.has_parameters = true;
      f.parameters.source = p.value("source", "");
      f.parameters.columns = p.at("columns").get<std::vector<std::string>>();
      f.parameters.analysis = ParseAnalysis(p);
    }
  } catch (const std::exception& e) {
    return DataLoss(path + ": malformed cycles file: " + e.what());
  }
  KEYANIM_RETURN_IF_ERROR(CheckAnalysis(f.pcs, path, ""));
  if (f.has_parameters) {
    KEYANIM_RETURN_IF_ERROR(CheckAnalysis(f.parameters.analysis, path, " (parameters)"));
    if (static_cast<int>(f.parameters.columns.size()) != f.parameters.analysis.num_dims)
      return DataLoss(path + ": 'parameters.columns' does not match 'parameters.num_dims'");
  }
  return f;
}

Result<CycleAnalysis> LoadCycles(const std::string& path) {
  KEYANIM_ASSIGN_OR_RETURN(CycleFile f, LoadCycleFile(path));
  return std::move(f.pcs);
}

}  // namespace keyanim
