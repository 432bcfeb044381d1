#include "keyanim/model/pose_matrix.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "keyanim/base/file_util.h"

namespace keyanim {

namespace {

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream ss(line);
  std::string f;
  while (std::getline(ss, f, ',')) {
    const size_t a = f.find_first_not_of(" \t\r"), b = f.find_last_not_of(" \t\r");
    fields.push_back(a == std::string::npos ? "" : f.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') fields.push_back("");
  return fields;
}

bool ParseDouble(const std::string& s, double* v) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *v = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno == 0;
}

}  // namespace

Result<Eigen::MatrixXd> LoadPoseMatrixCsv(const std::string& path) {
  KEYANIM_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  const std::string name = BaseName(path);
  std::vector<std::vector<double>> rows;
  std::stringstream in(text);
  std::string line;
  int line_no = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::vector<std::string> fields = SplitFields(line);
    std::vector<double> row(fields.size());
    bool numeric = true;
    size_t bad = 0;
    for (size_t i = 0; i < fields.size() && numeric; ++i)
      if (!ParseDouble(fields[i], &row[i])) numeric = false, bad = i;
    if (first && !numeric) {  // a header line
      first = false;
      continue;
    }
    first = false;
    if (!numeric)
      return DataLoss(name + ": line " + std::to_string(line_no) + ", column " +
                      std::to_string(bad + 1) + ": '" + fields[bad] + "' is not a number");
    for (size_t i = 0; i < row.size(); ++i)
      if (!std::isfinite(row[i]))
        return DataLoss(name + ": line " + std::to_string(line_no) + ", column " +
                        std::to_string(i + 1) + " is not finite");
    if (!rows.empty() && row.size() != rows[0].size())
      return DataLoss(name + ": line " + std::to_string(line_no) + " has " +
                      std::to_string(row.size()) + " columns, expected " +
                      std::to_string(rows[0].size()));
    rows.push_back(std::move(row));
  }
  if (rows.empty()) return DataLoss(name + ": no pose rows");
  Eigen::MatrixXd m(rows.size(), rows[0].size());
  for (size_t r = 0; r < rows.size(); ++r)
    for (size_t c = 0; c < rows[r].size(); ++c) m(r, c) = rows[r][c];
  return m;
}

Status SavePoseMatrixCsv(const std::string& path, const Eigen::MatrixXd& poses,
                         const std::vector<std::string>& columns) {
  std::ostringstream out;
  out.precision(17);
  for (size_t i = 0; i < columns.size(); ++i) out << (i ? "," : "") << columns[i];
  if (!columns.empty()) out << "\n";
  for (Eigen::Index r = 0; r < poses.rows(); ++r) {
    for (Eigen::Index c = 0; c < poses.cols(); ++c) out << (c ? "," : "") << poses(r, c);
    out << "\n";
  }
  return WriteFileAtomic(path, out.str());
}

}  // namespace keyanim
