#include "keyanim/model/analysis_model.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>

#include "base/json_format.h"
#include "base/json_int.h"
#include "keyanim/base/file_util.h"
#include "keyanim/video/image.h"

namespace keyanim {

namespace fs = std::filesystem;
using nlohmann::json;

Status AnalysisOptions::Validate() const {
  KEYANIM_RETURN_IF_ERROR(pca.Validate());
  return fourier.Validate();
}

Status AnalysisModel::Validate() const {
  const Eigen::Index p = static_cast<Eigen::Index>(width) * height;
  auto bad = [](const std::string& what) { return InvalidArgument("analysis model: " + what); };
  if (width < 1 || height < 1) return bad("image size must be positive");
  if (!(fps >= 0.0)) return bad("fps must be >= 0");
  if (num_frames < 2) return bad("needs at least 2 frames");
  if (mean_image.size() != p)
    return bad("mean image has " + std::to_string(mean_image.size()) + " pixels, expected " +
               std::to_string(p));
  if (components.rows() != p || components.cols() < 1) return bad("components must be p x nv");
  const Eigen::Index nv = components.cols();
  if (eigenvalues.size() < nv || energy_curve.size() != eigenvalues.size())
    return bad("eigenvalues and energy curve must hold at least nv values");
  if (trajectories.rows() != num_frames || trajectories.cols() != nv)
    return bad("trajectories must be n x nv");
  if (filtered_trajectories.size() &&
      (filtered_trajectories.rows() != num_frames || filtered_trajectories.cols() != nv ||
       filter_energy_kept.size() != nv))
    return bad("filtered trajectories must be n x nv with nv energy fractions");
  if (!frame_files.empty() && static_cast<int>(frame_files.size()) != num_frames)
    return bad("frame_files must list n files");
  if (!mean_image.allFinite() || !components.allFinite() || !trajectories.allFinite() ||
      !filtered_trajectories.allFinite() || !eigenvalues.allFinite())
    return bad("non-finite values");
  return Status::Ok();
}

namespace {

// The model of a PCA of n frames (+ the filter of its trajectories).
Result<AnalysisModel> ModelOf(PcaResult pca, int width, int height, Eigen::Index n,
                              const AnalysisOptions& options) {
  AnalysisModel m;
  m.width = width, m.height = height, m.num_frames = static_cast<int>(n);
  m.options = options;
  m.mean_image = pca.mean;
  m.components = std::move(pca.components);
  m.eigenvalues = pca.eigenvalues;
  m.energy_curve = pca.energy_curve;
  m.energy_kept = pca.energy_kept;
  m.trajectories = std::move(pca.trajectories);
  if (options.fourier_filter) {
    KEYANIM_ASSIGN_OR_RETURN(FourierFilterResult f, FourierFilter(m.trajectories, options.fourier));
    m.filtered_trajectories = std::move(f.filtered);
    m.filter_energy_kept = f.energy_kept;
    m.filter_total_energy_kept = f.total_energy_kept;
  }
  return m;
}

Status CheckFrameSize(Eigen::Index pixels, int width, int height) {
  if (static_cast<Eigen::Index>(width) * height == pixels) return Status::Ok();
  return InvalidArgument("analyze: frames have " + std::to_string(pixels) + " pixels, not " +
                         std::to_string(width) + " x " + std::to_string(height));
}

}  // namespace

Result<AnalysisModel> AnalyzeFrames(const Eigen::MatrixXd& frames, int width, int height,
                                    const AnalysisOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  KEYANIM_RETURN_IF_ERROR(CheckFrameSize(frames.cols(), width, height));
  KEYANIM_ASSIGN_OR_RETURN(PcaResult pca, ComputePca(frames, options.pca));
  return ModelOf(std::move(pca), width, height, frames.rows(), options);
}

Result<AnalysisModel> AnalyzeFrames(const FrameRows& frames, int width, int height,
                                    const AnalysisOptions& options) {
  KEYANIM_RETURN_IF_ERROR(options.Validate());
  KEYANIM_RETURN_IF_ERROR(CheckFrameSize(frames.cols(), width, height));
  KEYANIM_ASSIGN_OR_RETURN(PcaResult pca, ComputePca(frames, options.pca));
  return ModelOf(std::move(pca), width, height, frames.rows(), options);
}

Result<AnalysisModel> AnalyzeSilhouetteFolder(const std::string& folder,
                                              const AnalysisOptions& options) {
  std::error_code ec;
  if (!fs::is_directory(folder, ec)) return NotFound(folder + ": not a folder");
  fs::path dir = fs::path(folder) / "silhouettes";
  if (!fs::is_directory(dir, ec)) dir = folder;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    std::string ext = e.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
    if (e.is_regular_file() && ext == ".png") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  if (files.size() < 2)
    return NotFound(dir.string() + ": needs at least 2 silhouette PNGs, found " +
                    std::to_string(files.size()));
  std::vector<uint8_t> bytes;  // n x p, row-major: frame i at i * p
  int w = 0, h = 0;
  for (size_t i = 0; i < files.size(); ++i) {
    KEYANIM_ASSIGN_OR_RETURN(Image im, ReadImage(files[i].string(), 1));
    if (i == 0) {
      w = im.width, h = im.height;
      bytes.resize(files.size() * im.data.size());
    } else if (im.width != w || im.height != h) {
      return InvalidArgument(files[i].filename().string() + ": silhouette is " +
                             std::to_string(im.width) + "x" + std::to_string(im.height) + ", " +
                             files[0].filename().string() + " is " + std::to_string(w) + "x" +
                             std::to_string(h));
    }
    std::copy(im.data.begin(), im.data.end(), bytes.begin() + i * im.data.size());
  }
  const Eigen::Index p = static_cast<Eigen::Index>(w) * h;
  const FrameRows frames(bytes.data(), static_cast<Eigen::Index>(files.size()), p);
  KEYANIM_ASSIGN_OR_RETURN(AnalysisModel m, AnalyzeFrames(frames, w, h, options));
  m.source_folder = folder;
  for (const auto& f : files) m.frame_files.push_back(f.filename().string());
  return m;
}

Eigen::MatrixXd SilhouetteMatrix(const Silhouettes& s) {
  Eigen::MatrixXd x(s.size(), static_cast<Eigen::Index>(s.width) * s.height);
  for (int i = 0; i < s.size(); ++i)
    for (Eigen::Index p = 0; p < x.cols(); ++p) x(i, p) = s.images[i].data[p] / 255.0;
  return x;
}

FrameRows SilhouetteRows(const Silhouettes& s) {
  std::vector<const uint8_t*> rows;
  rows.reserve(s.images.size());
  for (const Image& im : s.images) rows.push_back(im.data.data());
  return FrameRows(std::move(rows), static_cast<Eigen::Index>(s.width) * s.height);
}

std::string ModelArraysPath(const std::string& model_path) {
  fs::path p(model_path);
  if (p.extension() == ".json") return p.replace_extension(".bin").string();
  return model_path + ".bin";
}

namespace {

// The arrays of the .bin, in file order.
std::vector<std::pair<std::string, Eigen::MatrixXd*>> Arrays(AnalysisModel& m,
                                                             Eigen::MatrixXd* vecs) {
  vecs[0] = m.mean_image, vecs[1] = m.eigenvalues, vecs[2] = m.energy_curve,
  vecs[3] = m.filter_energy_kept;
  return {{"mean_image", &vecs[0]},          {"components", &m.components},
          {"eigenvalues", &vecs[1]},         {"energy_curve", &vecs[2]},
          {"trajectories", &m.trajectories}, {"filtered_trajectories", &m.filtered_trajectories},
          {"filter_energy_kept", &vecs[3]}};
}

}  // namespace

Status SaveAnalysisModel(const std::string& path, const AnalysisModel& model) {
  KEYANIM_RETURN_IF_ERROR(model.Validate().WithContext(BaseName(path)));
  AnalysisModel copy = model;
  Eigen::MatrixXd vecs[4];
  std::string bin;
  json arrays = json::array();
  for (auto& [name, mat] : Arrays(copy, vecs)) {
    static_assert(sizeof(double) == 8, "float64 arrays");
    arrays.push_back(
        {{"name", name}, {"rows", mat->rows()}, {"cols", mat->cols()}, {"offset", bin.size()}});
    // x86-64 and AArch64 are little-endian, the file's byte order.
    bin.append(reinterpret_cast<const char*>(mat->data()), mat->size() * sizeof(double));
  }
  const AnalysisOptions& o = model.options;
  json j = {{"format", "keyanim-analysis-model"},
            {"version", 1},
            {"width", model.width},
            {"height", model.height},
            {"num_frames", model.num_frames},
            {"fps", model.fps},
            {"num_components", model.num_components()},
            {"energy_kept", model.energy_kept},
            {"filter_total_energy_kept", model.filter_total_energy_kept},
            {"source_folder", model.source_folder},
            {"frame_files", model.frame_files},
            {"options",
             {{"energy_fraction", o.pca.energy_fraction},
              {"min_components", o.pca.min_components},
              {"rank_tolerance", o.pca.rank_tolerance},
              {"fourier_filter", o.fourier_filter},
              {"fourier_num_peaks", o.fourier.num_peaks}}},
            {"arrays_file", fs::path(ModelArraysPath(path)).filename().string()},
            {"arrays_layout", "float64 little-endian, column-major"},
            {"arrays", arrays}};
  KEYANIM_RETURN_IF_ERROR(WriteFileAtomic(ModelArraysPath(path), bin));
  return WriteFileAtomic(path, j.dump(1) + "\n");
}

namespace {

// An integer field in [lo, hi]; a float, a string or an out-of-range number is
// refused here, before anything is sized from it.
Result<int64_t> IntField(const json& j, const char* key, int64_t lo, int64_t hi) {
  try {
    return internal::JsonInt<int64_t>(j.at(key), key, lo, hi);
  } catch (const internal::JsonIntError& e) {
    return DataLoss(e.what());
  }
}

// One array of the .bin: its shape is checked against the .bin's size (and a
// vector's against one column) before the matrix is allocated.
Status ReadArray(const json& a, const std::string& aname, bool is_vector, const std::string& bin,
                 const std::string& path, const std::string& bin_name, Eigen::MatrixXd* mat) {
  const int64_t doubles = static_cast<int64_t>(bin.size() / sizeof(double));
  auto field = [&](const char* key, int64_t hi) -> Result<int64_t> {
    auto v = IntField(a, key, 0, hi);
    if (!v.ok()) return v.status().WithContext(path + ": array '" + aname + "'");
    return v;
  };
  KEYANIM_ASSIGN_OR_RETURN(const int64_t rows, field("rows", std::numeric_limits<int64_t>::max()));
  KEYANIM_ASSIGN_OR_RETURN(const int64_t cols, field("cols", std::numeric_limits<int64_t>::max()));
  KEYANIM_ASSIGN_OR_RETURN(const int64_t offset,
                           field("offset", std::numeric_limits<int64_t>::max()));
  if (is_vector && cols != 1)
    return DataLoss(path + ": array '" + aname + "' is a vector but has " + std::to_string(cols) +
                    " columns");
  // rows * cols may overflow; compare against the .bin's capacity by division.
  const bool fits = cols == 0 || rows <= doubles / cols;
  const int64_t count = fits ? rows * cols : 0;
  if (!fits || offset > static_cast<int64_t>(bin.size()) ||
      count * 8 > static_cast<int64_t>(bin.size()) - offset)
    return DataLoss(bin_name + ": truncated (array '" + aname + "' of " + std::to_string(rows) +
                    " x " + std::to_string(cols) + " at byte " + std::to_string(offset) +
                    " does not fit in the file's " + std::to_string(bin.size()) + " bytes)");
  mat->resize(rows, cols);
  if (count) std::memcpy(mat->data(), bin.data() + offset, static_cast<size_t>(count) * 8);
  return Status::Ok();
}

// The header's sizes, each bounded so that width * height and every count fit.
Status ReadHeader(const json& j, AnalysisModel* m) {
  constexpr int64_t kMaxSide = 1 << 16;
  KEYANIM_ASSIGN_OR_RETURN(const int64_t w, IntField(j, "width", 1, kMaxSide));
  KEYANIM_ASSIGN_OR_RETURN(const int64_t h, IntField(j, "height", 1, kMaxSide));
  KEYANIM_ASSIGN_OR_RETURN(const int64_t n, IntField(j, "num_frames", 2, 1 << 30));
  m->width = static_cast<int>(w), m->height = static_cast<int>(h);
  m->num_frames = static_cast<int>(n);
  m->fps = j.value("fps", 0.0);
  m->energy_kept = j.at("energy_kept");
  m->filter_total_energy_kept = j.at("filter_total_energy_kept");
  m->source_folder = j.value("source_folder", "");
  m->frame_files = j.value("frame_files", std::vector<std::string>{});
  const json& o = j.at("options");
  m->options.pca.energy_fraction = o.at("energy_fraction");
  KEYANIM_ASSIGN_OR_RETURN(const int64_t min_nv, IntField(o, "min_components", 0, 1 << 20));
  m->options.pca.min_components = static_cast<int>(min_nv);
  m->options.pca.rank_tolerance = o.at("rank_tolerance");
  m->options.fourier_filter = o.at("fourier_filter");
  KEYANIM_ASSIGN_OR_RETURN(const int64_t peaks, IntField(o, "fourier_num_peaks", 0, 1 << 20));
  m->options.fourier.num_peaks = static_cast<int>(peaks);
  return Status::Ok();
}

// Errors name `path`, or the .bin for what concerns the arrays file.
Status ReadModel(const std::string& path, const json& j, AnalysisModel* m) {
  if (!internal::HasJsonFormat(j, "keyanim-analysis-model"))
    return DataLoss(path + ": not a keyanim analysis model (format field)");
  if (!j.contains("version") || internal::JsonInt(j.at("version"), "version") != 1)
    return DataLoss(path + ": unsupported model version " + j.value("version", json(0)).dump());
  KEYANIM_RETURN_IF_ERROR(ReadHeader(j, m).WithContext(path));
  const std::string bin_path =
      (fs::path(path).parent_path() / j.at("arrays_file").get<std::string>()).string();
  KEYANIM_ASSIGN_OR_RETURN(std::string bin, ReadFile(bin_path));
  std::map<std::string, json> by_name;
  for (const json& a : j.at("arrays")) by_name[a.at("name")] = a;
  Eigen::MatrixXd vecs[4];
  for (auto& [aname, mat] : Arrays(*m, vecs)) {
    if (!by_name.count(aname)) return DataLoss(path + ": array '" + aname + "' missing");
    const bool is_vector = mat >= vecs && mat < vecs + 4;
    KEYANIM_RETURN_IF_ERROR(ReadArray(by_name[aname], aname, is_vector, bin, path, bin_path, mat));
  }
  m->mean_image = vecs[0], m->eigenvalues = vecs[1], m->energy_curve = vecs[2];
  m->filter_energy_kept = vecs[3];
  return m->Validate().WithContext(path);
}

}  // namespace

Result<AnalysisModel> LoadAnalysisModel(const std::string& path) {
  KEYANIM_ASSIGN_OR_RETURN(std::string text, ReadFile(path));
  AnalysisModel m;
  try {
    const json j = json::parse(text);
    KEYANIM_RETURN_IF_ERROR(ReadModel(path, j, &m));
  } catch (const std::exception& e) {
    return DataLoss(path + ": bad model JSON: " + e.what());
  }
  return m;
}

}  // namespace keyanim
