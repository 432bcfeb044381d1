// The bounded import's wire format of a Rig (rig_wire.h). Layout, in order:
// the Rig's strings and unit scale, the skeleton (names, parents, rest
// transforms), each mesh (name, positions, normals, uvs, triangles,
// influences, inverse binds), each clip (name, fps, frames, translation
// flags), then the warnings. A count precedes every sequence; a Transform is
// 10 doubles (translation, quaternion x y z w, scale).
#include "rig_wire.h"

#include <cstdint>
#include <cstring>
#include <type_traits>

namespace keyanim::rig_wire {
namespace {

// A new member of these structs must be added to the encoding below: the
// sizes (libstdc++, LP64) catch one that is not.
#if defined(__LP64__) && defined(_GLIBCXX_USE_CXX11_ABI) && _GLIBCXX_USE_CXX11_ABI
static_assert(sizeof(Rig) == 256, "Rig changed: update rig_wire.cc");
static_assert(sizeof(Skeleton) == 72, "Skeleton changed: update rig_wire.cc");
static_assert(sizeof(SkinnedMesh) == 144, "SkinnedMesh changed: update rig_wire.cc");
static_assert(sizeof(Clip) == 104, "Clip changed: update rig_wire.cc");
static_assert(sizeof(Transform) == 96, "Transform changed: update rig_wire.cc");
#endif

// Writes at out, or only counts the bytes when out is null (EncodedSize).
class Writer {
 public:
  explicit Writer(char* out) : out_(out) {}
  size_t size() const { return size_; }
  template <typename T>
  void Raw(const T* data, size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    if (out_ && n > 0) std::memcpy(out_ + size_, data, n * sizeof(T));
    size_ += n * sizeof(T);
  }
  void Count(size_t n) {
    const uint64_t v = n;
    Raw(&v, 1);
  }
  void Int(int v) { Raw(&v, 1); }
  void Double(double v) { Raw(&v, 1); }
  void String(const std::string& s) {
    Count(s.size());
    Raw(s.data(), s.size());
  }
  void Pose(const Transform& t) {
    Raw(t.translation.data(), 3);
    Raw(t.rotation.coeffs().data(), 4);
    Raw(t.scale.data(), 3);
  }
  template <typename Matrix>
  void Rows(const Matrix& m) {  // a fixed-column, column-major matrix
    Count(static_cast<size_t>(m.rows()));
    Raw(m.data(), static_cast<size_t>(m.size()));
  }

 private:
  char* out_;
  size_t size_ = 0;
};

class Reader {
 public:
  Reader(const char* data, size_t size) : data_(data), size_(size) {}
  bool ok() const { return ok_; }
  bool done() const { return ok_ && pos_ == size_; }

  template <typename T>
  void Raw(T* data, size_t n) {
    if (!Fits(n, sizeof(T))) return;
    if (n > 0) std::memcpy(static_cast<void*>(data), data_ + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  // A count of items of at least `item_bytes` each, 0 once the buffer is
  // short: no count can ask for more than the bytes left.
  size_t Count(size_t item_bytes) {
    uint64_t v = 0;
    Raw(&v, 1);
    if (!ok_ || (item_bytes > 0 && v > (size_ - pos_) / item_bytes)) {
      ok_ = false;
      return 0;
    }
    return static_cast<size_t>(v);
  }
  int Int() {
    int v = 0;
    Raw(&v, 1);
    return v;
  }
  double Double() {
    double v = 0;
    Raw(&v, 1);
    return v;
  }
  std::string String() {
    std::string s(Count(1), '\0');
    Raw(s.data(), s.size());
    return s;
  }
  Transform Pose() {
    Transform t;
    Raw(t.translation.data(), 3);
    Raw(t.rotation.coeffs().data(), 4);
    Raw(t.scale.data(), 3);
    return t;
  }
  template <typename Matrix>
  void Rows(Matrix* m) {
    const size_t row_bytes = Matrix::ColsAtCompileTime * sizeof(typename Matrix::Scalar);
    m->resize(static_cast<Eigen::Index>(Count(row_bytes)), Matrix::ColsAtCompileTime);
    Raw(m->data(), static_cast<size_t>(m->size()));
  }

 private:
  bool Fits(size_t n, size_t size) {
    if (ok_ && n <= (size_ - pos_) / size) return true;
    ok_ = false;
    return false;
  }
  const char* data_;
  size_t size_;
  size_t pos_ = 0;
  bool ok_ = true;
};

constexpr size_t kPoseBytes = 10 * sizeof(double);

void EncodeMesh(const SkinnedMesh& m, Writer* w) {
  w->String(m.name);
  w->Rows(m.positions);
  w->Rows(m.normals);
  w->Rows(m.uvs);
  w->Rows(m.triangles);
  w->Count(m.influences.size());
  for (const auto& vertex : m.influences) {
    w->Count(vertex.size());
    for (const SkinInfluence& in : vertex) {
      w->Int(in.joint);
      w->Double(in.weight);
    }
  }
  w->Count(m.inverse_bind.size());
  for (const Eigen::Matrix4d& b : m.inverse_bind) w->Raw(b.data(), 16);
}

void DecodeMesh(Reader* r, SkinnedMesh* m) {
  m->name = r->String();
  r->Rows(&m->positions);
  r->Rows(&m->normals);
  r->Rows(&m->uvs);
  r->Rows(&m->triangles);
  m->influences.resize(r->Count(sizeof(uint64_t)));
  for (auto& vertex : m->influences) {
    vertex.resize(r->Count(sizeof(int) + sizeof(double)));
    for (SkinInfluence& in : vertex) {
      in.joint = r->Int();
      in.weight = r->Double();
    }
  }
  m->inverse_bind.resize(r->Count(16 * sizeof(double)));
  for (Eigen::Matrix4d& b : m->inverse_bind) r->Raw(b.data(), 16);
}

void EncodeClip(const Clip& c, Writer* w) {
  w->String(c.name);
  w->Double(c.fps);
  w->Count(c.frames.size());
  for (const auto& frame : c.frames) {
    w->Count(frame.size());
    for (const Transform& t : frame) w->Pose(t);
  }
  w->Count(c.has_translation.size());
  for (bool b : c.has_translation) w->Int(b ? 1 : 0);
}

void DecodeClip(Reader* r, Clip* c) {
  c->name = r->String();
  c->fps = r->Double();
  c->frames.resize(r->Count(sizeof(uint64_t)));
  for (auto& frame : c->frames) {
    frame.resize(r->Count(kPoseBytes));
    for (Transform& t : frame) t = r->Pose();
  }
  c->has_translation.resize(r->Count(sizeof(int)));
  for (size_t j = 0; j < c->has_translation.size(); ++j) c->has_translation[j] = r->Int() != 0;
}

void Encode(const Rig& rig, const std::vector<std::string>& warnings, Writer& w) {
  w.String(rig.source_path);
  w.String(rig.source_format);
  w.String(rig.source_up_axis);
  w.String(rig.source_forward_axis);
  w.Double(rig.unit_scale_applied);
  const Skeleton& s = rig.skeleton;
  w.Count(s.names.size());
  for (const std::string& name : s.names) w.String(name);
  w.Count(s.parents.size());
  w.Raw(s.parents.data(), s.parents.size());
  w.Count(s.rest_local.size());
  for (const Transform& t : s.rest_local) w.Pose(t);
  w.Count(rig.meshes.size());
  for (const SkinnedMesh& m : rig.meshes) EncodeMesh(m, &w);
  w.Count(rig.clips.size());
  for (const Clip& c : rig.clips) EncodeClip(c, &w);
  w.Count(warnings.size());
  for (const std::string& warning : warnings) w.String(warning);
}

}  // namespace

size_t EncodedSize(const Rig& rig, const std::vector<std::string>& warnings) {
  Writer count(nullptr);
  Encode(rig, warnings, count);
  return count.size();
}

void EncodeRig(const Rig& rig, const std::vector<std::string>& warnings, char* out) {
  Writer w(out);
  Encode(rig, warnings, w);
}

Status DecodeRig(const char* data, size_t size, const std::string& path, Rig* rig,
                 std::vector<std::string>* warnings) {
  Reader r(data, size);
  rig->source_path = r.String();
  rig->source_format = r.String();
  rig->source_up_axis = r.String();
  rig->source_forward_axis = r.String();
  rig->unit_scale_applied = r.Double();
  Skeleton& s = rig->skeleton;
  s.names.resize(r.Count(sizeof(uint64_t)));
  for (std::string& name : s.names) name = r.String();
  s.parents.resize(r.Count(sizeof(int)));
  r.Raw(s.parents.data(), s.parents.size());
  s.rest_local.resize(r.Count(kPoseBytes));
  for (Transform& t : s.rest_local) t = r.Pose();
  // The smallest encoded mesh or clip is its counts alone.
  rig->meshes.resize(r.Count(7 * sizeof(uint64_t)));
  for (SkinnedMesh& m : rig->meshes) DecodeMesh(&r, &m);
  rig->clips.resize(r.Count(3 * sizeof(uint64_t) + sizeof(double)));
  for (Clip& c : rig->clips) DecodeClip(&r, &c);
  const size_t n = r.Count(sizeof(uint64_t));
  for (size_t i = 0; i < n && r.ok(); ++i) {
    std::string warning = r.String();
    if (warnings) warnings->push_back(std::move(warning));
  }
  if (!r.done())
    return Internal(path + ": the bounded import's result is malformed (" + std::to_string(size) +
                    " bytes)");
  return Status::Ok();
}

}  // namespace keyanim::rig_wire
