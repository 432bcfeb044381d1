// `keyanim view`: a GLFW window (GL 3.3 core through glad), Dear ImGui
// controls, and the same scene drawn headless (EGL) for --screenshot.
#include "keyanim/viewer/viewer_app.h"

#include <glad/gl.h>
// glad first: GLFW must not pull in the system GL header.
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "keyanim/anim/ten_parameters.h"
#include "keyanim/base/file_util.h"
#include "keyanim/exporter/rig_import.h"
#include "keyanim/rig/build_pieces.h"
#include "keyanim/video/frame_source.h"
#include "keyanim/video/silhouettes.h"
#include "keyanim/viewer/gl_context.h"
#include "scene_renderer.h"

namespace keyanim {
namespace {

using gl::DisplayMode;

Result<DisplayMode> ParseMode(const std::string& m) {
  if (m == "skinned" || m == "mesh") return DisplayMode::kSkinned;
  if (m == "pieces") return DisplayMode::kPieces;
  if (m == "ellipsoids") return DisplayMode::kEllipsoids;
  if (m == "skeleton") return DisplayMode::kSkeleton;
  return InvalidArgument("--mode '" + m + "': expected skinned, pieces, ellipsoids or skeleton");
}

Status ParseViewSize(const std::string& text, int* w, int* h) {
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", w, &x, h, &extra) != 3 || (x != 'x' && x != 'X') ||
      *w < 16 || *h < 16 || *w > 8192 || *h > 8192)
    return InvalidArgument("--size '" + text + "': expected WxH, e.g. 1280x720");
  return Status::Ok();
}

// Reads every frame of a video or image folder up front (clips are short:
// 120 frames of 320x180 are 20 MB), so scrubbing is instant.
Result<std::vector<Image>> ReadAllFrames(const std::string& path) {
  KEYANIM_ASSIGN_OR_RETURN(auto source, FrameSource::Open(path));
  std::vector<Image> frames;
  Image im;
  while (true) {
    KEYANIM_ASSIGN_OR_RETURN(bool more, source->Next(&im));
    if (!more) break;
    frames.push_back(im);
  }
  return frames;
}

namespace fs = std::filesystem;

// A params file played as clip `clip`; `edited` starts as the file's
// parameters and takes the panel's slider edits.
struct TenState {
  bool active = false;
  int clip = -1;
  TenParameters params;
  TenParameterRig rig;
  Eigen::MatrixXd edited;
};

struct Scene {
  Rig rig;
  RigPieces pieces;
  std::vector<Image> video, silhouettes;
  TenState ten;
  std::vector<int> key_frames;  // timeline markers
};

bool IsParamsFile(const std::string& path) {
  const std::string suffix = ".params.json";
  return path.size() >= suffix.size() &&
         path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Frame `frame` of clip `clip`: the 10-parameter clip is evaluated live.
std::vector<Transform> PoseAt(const Scene& s, int clip, int frame) {
  if (s.ten.active && clip == s.ten.clip)
    return EvaluateTenParameters(s.ten.rig, s.rig.skeleton, s.ten.edited.row(frame));
  return s.rig.clips[clip].frames[frame];
}

Result<std::string> ResolveRig(const ViewerOptions& o, const TenParameters& t) {
  if (!o.rig.empty()) return o.rig;
  if (t.rig_path.empty()) return InvalidArgument(o.file + ": records no rig; pass --rig RIG");
  std::error_code ec;
  if (fs::exists(t.rig_path, ec)) return t.rig_path;
  const fs::path beside = fs::path(o.file).parent_path() / t.rig_path;
  if (fs::exists(beside, ec)) return beside.string();
  return NotFound(o.file + ": its rig '" + t.rig_path + "' is not found; pass --rig RIG");
}

Status LoadTenParameters(const ViewerOptions& o, Scene& s) {
  TenState& t = s.ten;
  KEYANIM_ASSIGN_OR_RETURN(t.params, ReadTenParameters(o.file));
  KEYANIM_ASSIGN_OR_RETURN(std::string rig_path, ResolveRig(o, t.params));
  KEYANIM_ASSIGN_OR_RETURN(s.rig, ImportRig(rig_path));
  TenParameterRigOptions to;
  to.rig_size = s.rig.Size();
  KEYANIM_ASSIGN_OR_RETURN(t.rig,
                           MakeTenParameterRig(t.params, s.rig.skeleton, BaseName(rig_path), to));
  t.edited = t.params.params;
  // The clip only carries the timing; its poses come from PoseAt.
  Clip c;
  c.name = "10 parameters";
  c.fps = t.params.fps;
  c.has_translation.assign(s.rig.skeleton.num_joints(), false);
  c.frames.assign(t.params.num_frames(), s.rig.skeleton.rest_local);
  s.rig.clips.insert(s.rig.clips.begin(), c);
  t.clip = 0;
  t.active = true;
  s.key_frames = t.params.key_frames;
  return Status::Ok();
}

// A params file's run folder holds silhouettes.json (whose "source" is the
// video) and silhouettes/: shown when --video / --silhouettes are not given.
void RunFolderDefaults(const ViewerOptions& o, Scene& s) {
  const fs::path dir = fs::path(o.file).parent_path();
  std::error_code ec;
  if (!fs::exists(dir / "silhouettes.json", ec)) return;
  Result<Silhouettes> sil = ReadSilhouettes(dir.string());
  if (!sil.ok()) return;
  if (o.silhouettes.empty()) s.silhouettes = sil->images;
  if (o.video.empty() && fs::exists(sil->source, ec)) {
    Result<std::vector<Image>> frames = ReadAllFrames(sil->source);
    if (frames.ok()) s.video = std::move(*frames);
  }
}

Result<Scene> LoadScene(const ViewerOptions& o) {
  Scene s;
  if (IsParamsFile(o.file)) {
    KEYANIM_RETURN_IF_ERROR(LoadTenParameters(o, s));
    RunFolderDefaults(o, s);
  } else {
    KEYANIM_ASSIGN_OR_RETURN(s.rig, ImportRig(o.file));
    std::error_code ec;
    const fs::path keys = fs::path(o.file).parent_path() / "keys.json";
    if (fs::exists(keys, ec)) {
      Result<std::vector<int>> k = ReadKeyFramesJson(keys.string());
      if (k.ok()) s.key_frames = *k;
    }
  }
  if (s.rig.clips.empty()) {
    // A rig without animations still shows its rest pose.
    Clip rest;
    rest.name = "rest";
    rest.frames.push_back(s.rig.skeleton.rest_local);
    rest.has_translation.assign(s.rig.skeleton.num_joints(), false);
    s.rig.clips.push_back(rest);
  }
  if (!s.rig.meshes.empty()) {
    auto pieces = BuildRigPieces(s.rig);
    if (pieces.ok()) s.pieces = std::move(*pieces);
  }
  if (!o.video.empty()) {
    KEYANIM_ASSIGN_OR_RETURN(s.video, ReadAllFrames(o.video));
  }
  if (!o.silhouettes.empty()) {
    KEYANIM_ASSIGN_OR_RETURN(s.silhouettes, ReadAllFrames(o.silhouettes));
  }
  return s;
}

int ClipIndex(const Rig& rig, const std::string& name) {
  for (size_t i = 0; i < rig.clips.size(); ++i)
    if (rig.clips[i].name == name) return static_cast<int>(i);
  return name.empty() ? 0 : -1;
}

// Bottom-up RGBA rows from glReadPixels -> top-down BGR Image.
Image ReadFramebuffer(int w, int h) {
  std::vector<uint8_t> rgba(static_cast<size_t>(w) * h * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  Image im = Image::Zeros(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        im.at(x, y, c) = rgba[(static_cast<size_t>(h - 1 - y) * w + x) * 4 + (2 - c)];
  return im;
}

void UploadTexture(GLuint tex, const Image& im) {
  glBindTexture(GL_TEXTURE_2D, tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  const GLenum fmt = im.channels == 1 ? GL_RED : im.channels == 3 ? GL_BGR : GL_BGRA;
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, im.width, im.height, 0, fmt, GL_UNSIGNED_BYTE,
               im.data.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  if (im.channels == 1) {
    const GLint swizzle[] = {GL_RED, GL_RED, GL_RED, GL_ONE};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
  }
}

// Copies `im` (top-down rows) into the bound draw framebuffer's rectangle
// whose top-left corner is (x, y) from the top, scaled to iw x ih: a blit
// needs no shader, and swapping the destination rows flips it upright.
void BlitInset(const Image& im, int x, int y, int iw, int ih, int fb_h) {
  Image rgb = im;
  if (im.channels == 1) {  // a blit reads only red from a one-channel texture
    rgb = Image::Zeros(im.width, im.height, 3);
    for (int r = 0; r < im.height; ++r)
      for (int c = 0; c < im.width; ++c)
        for (int k = 0; k < 3; ++k) rgb.at(c, r, k) = im.at(c, r, 0);
  }
  GLuint tex = 0, read = 0;
  glGenTextures(1, &tex);
  UploadTexture(tex, rgb);
  GLint draw = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &draw);
  glGenFramebuffers(1, &read);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, read);
  glFramebufferTexture2D(GL_READ_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
  glBlitFramebuffer(0, 0, rgb.width, rgb.height, x, fb_h - y, x + iw, fb_h - y - ih,
                    GL_COLOR_BUFFER_BIT, GL_LINEAR);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, static_cast<GLuint>(draw));
  glDeleteFramebuffers(1, &read);
  glDeleteTextures(1, &tex);
}

// The video and silhouette insets of a screenshot: stacked at the top left,
// a quarter of the width each.
void DrawInsets(const Scene& s, int frame, int w, int h) {
  int y = 8;
  for (const std::vector<Image>* frames : {&s.video, &s.silhouettes}) {
    if (frames->empty()) continue;
    const Image& im = (*frames)[std::min<size_t>(frame, frames->size() - 1)];
    const int iw = w / 4, ih = iw * im.height / std::max(im.width, 1);
    BlitInset(im, 8, y, iw, ih, h);
    y += ih + 4;
  }
}

Status HeadlessScreenshot(const ViewerOptions& o, Scene& s, int clip_index, DisplayMode mode, int w,
                          int h) {
  const Clip& clip = s.rig.clips[clip_index];
  KEYANIM_ASSIGN_OR_RETURN(auto context, CreateHeadlessGlContext());
  GLuint fbo = 0, rb[2] = {0, 0};
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glGenRenderbuffers(2, rb);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
  glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
  Image im;
  {
    gl::SceneRenderer scene;
    KEYANIM_RETURN_IF_ERROR(scene.Init(s.rig, s.pieces));
    const int f = std::clamp(o.frame, 0, clip.num_frames() - 1);
    scene.Draw(PoseAt(s, clip_index, f), gl::OrbitCamera::Side(s.rig, w, h), mode, w, h, true);
    DrawInsets(s, f, w, h);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
    im = ReadFramebuffer(w, h);
  }
  glDeleteFramebuffers(1, &fbo);
  glDeleteRenderbuffers(2, rb);
  return WriteImage(o.screenshot, im);
}

struct PlayState {
  int clip = 0;
  double time_s = 0.0, speed = 1.0;
  bool playing = true, loop = true, grid = true;
  int mode = 0;
  gl::OrbitCamera camera;
};

int FrameAt(const Clip& clip, double t) {
  return std::clamp(static_cast<int>(std::floor(t * clip.fps + 1e-6)), 0, clip.num_frames() - 1);
}

// A marker under the timeline slider at each key frame. The positions follow
// Dear ImGui 1.86's SliderBehaviorT: 2 px padding, an integer grab of
// max(width / frames, GrabMinSize), its centre spanning the rest.
void KeyMarkers(const std::vector<int>& keys, int frames, float width) {
  if (keys.empty() || frames < 2) return;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  const float pad = 2.0f, slider = width - 2 * pad;
  const float grab = std::max(slider / frames, ImGui::GetStyle().GrabMinSize);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  for (int k : keys) {
    if (k < 0 || k >= frames) continue;
    const float x = lo.x + pad + grab / 2 + (slider - grab) * k / (frames - 1);
    draw->AddTriangleFilled(ImVec2(x, hi.y - 6), ImVec2(x - 4, hi.y + 2), ImVec2(x + 4, hi.y + 2),
                            IM_COL32(255, 170, 40, 255));
  }
}

// The study's ten parameters of the current frame as sliders; an edit
// changes that frame's parameters (in memory) and pauses, so the rig moves
// at once and stays where it was put. "reset" restores the file's values.
void TenParameterSliders(Scene& s, PlayState& p, int frame) {
  TenState& t = s.ten;
  if (!t.active || p.clip != t.clip) return;
  if (!ImGui::CollapsingHeader("10 parameters", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextDisabled("edits frame %d (the file is not changed)", frame);
  const char* names[6] = {"pelvis tx", "pelvis ty", "pelvis tz",
                          "pelvis rx", "pelvis ry", "pelvis rz"};
  const Eigen::MatrixXd& file = t.params.params;
  for (int c = 0; c < t.edited.cols(); ++c) {
    float lo = -180, hi = 180;
    if (c < 3) {
      lo = static_cast<float>(file(frame, c) - s.rig.Size());
      hi = static_cast<float>(file(frame, c) + s.rig.Size());
    } else if (c >= 6) {
      lo = static_cast<float>(std::min(-0.5, file.col(c).minCoeff() - 0.1));
      hi = static_cast<float>(std::max(1.5, file.col(c).maxCoeff() + 0.1));
    }
    const std::string label =
        c < 6 ? names[c] : "w key " + std::to_string(t.params.key_frames[c - 6]);
    float v = static_cast<float>(t.edited(frame, c));
    if (ImGui::SliderFloat(label.c_str(), &v, lo, hi, "%.3f")) {
      t.edited(frame, c) = v;
      p.playing = false;
    }
  }
  if (ImGui::Button("reset frame")) t.edited.row(frame) = file.row(frame);
  ImGui::SameLine();
  if (ImGui::Button("reset all")) t.edited = file;
}

void Panel(Scene& s, PlayState& p, int w, int h, GLuint tex[2]) {
  const Clip& clip = s.rig.clips[p.clip];
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("keyanim");
  ImGui::Text("%s", std::filesystem::path(s.rig.source_path).filename().c_str());
  if (ImGui::BeginCombo("animation", clip.name.c_str())) {
    for (size_t i = 0; i < s.rig.clips.size(); ++i)
      if (ImGui::Selectable(s.rig.clips[i].name.c_str(), static_cast<int>(i) == p.clip))
        p.clip = static_cast<int>(i), p.time_s = 0;
    ImGui::EndCombo();
  }
  const char* modes[] = {"skinned mesh", "pieces", "ellipsoids", "skeleton"};
  ImGui::Combo("display", &p.mode, modes, 4);
  if (ImGui::Button(p.playing ? "pause" : "play")) p.playing = !p.playing;
  ImGui::SameLine();
  ImGui::Checkbox("loop", &p.loop);
  ImGui::SameLine();
  ImGui::Checkbox("grid", &p.grid);
  float speed = static_cast<float>(p.speed);
  if (ImGui::SliderFloat("speed", &speed, 0.05f, 4.0f, "%.2fx")) p.speed = speed;
  int frame = FrameAt(clip, p.time_s);
  // The timeline: scrubbing sets the time to the frame's start.
  const float timeline_w = ImGui::CalcItemWidth();
  if (ImGui::SliderInt("frame", &frame, 0, clip.num_frames() - 1))
    p.time_s = frame / clip.fps, p.playing = false;
  KeyMarkers(s.key_frames, clip.num_frames(), timeline_w);
  if (!s.key_frames.empty()) {
    ImGui::TextUnformatted("keys:");
    for (int k : s.key_frames) {
      ImGui::SameLine();
      if (ImGui::SmallButton(std::to_string(k).c_str()) && k < clip.num_frames())
        p.time_s = k / clip.fps, p.playing = false, frame = k;
    }
  }
  TenParameterSliders(s, p, frame);
  if (ImGui::Button("side view")) p.camera = gl::OrbitCamera::Side(s.rig, w, h);
  ImGui::SameLine();
  ImGui::TextDisabled("space play, arrows step, F frame");
  for (int k = 0; k < 2; ++k) {
    const std::vector<Image>& frames = k == 0 ? s.video : s.silhouettes;
    if (frames.empty()) continue;
    const Image& im = frames[std::min<size_t>(frame, frames.size() - 1)];
    UploadTexture(tex[k], im);
    const float iw = 340.0f, ih = iw * im.height / std::max(im.width, 1);
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex[k])), ImVec2(iw, ih));
  }
  ImGui::End();
}

void HandleInput(GLFWwindow* win, Scene& s, PlayState& p, int w, int h) {
  ImGuiIO& io = ImGui::GetIO();
  const Clip& clip = s.rig.clips[p.clip];
  if (!io.WantCaptureKeyboard) {
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space))) p.playing = !p.playing;
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow)))
      p.playing = false, p.time_s = (FrameAt(clip, p.time_s) + 1) % clip.num_frames() / clip.fps;
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow)))
      p.playing = false,
      p.time_s = (FrameAt(clip, p.time_s) + clip.num_frames() - 1) % clip.num_frames() / clip.fps;
    if (ImGui::IsKeyPressed(GLFW_KEY_F)) {
      const gl::OrbitCamera side = gl::OrbitCamera::Side(s.rig, w, h);
      p.camera.target = side.target, p.camera.distance = side.distance;
      p.camera.focal_px = side.focal_px;
    }
  }
  if (!io.WantCaptureMouse) {
    if (ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
      p.camera.yaw_deg -= io.MouseDelta.x * 0.4;
      p.camera.pitch_deg = std::clamp(p.camera.pitch_deg + io.MouseDelta.y * 0.4, -89.0, 89.0);
    }
    if (io.MouseWheel != 0) p.camera.distance *= std::pow(0.9, io.MouseWheel);
  }
  (void)win;
}

Status RunWindow(const ViewerOptions& o, Scene& s, int clip_index, DisplayMode mode, int w, int h) {
  glfwSetErrorCallback([](int, const char*) {});
  if (!glfwInit())
    return FailedPrecondition("view: cannot open a window (no display? set DISPLAY)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GL_TRUE);
  GLFWwindow* win = glfwCreateWindow(w, h, ("keyanim view - " + o.file).c_str(), nullptr, nullptr);
  if (!win) {
    glfwTerminate();
    return FailedPrecondition("view: cannot create an OpenGL 3.3 core window");
  }
  glfwMakeContextCurrent(win);
  glfwSwapInterval(1);
  Status status = Status::Ok();
  if (!gladLoadGL(glfwGetProcAddress)) status = FailedPrecondition("view: cannot load OpenGL");
  if (status.ok()) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;
    ImGui_ImplGlfw_InitForOpenGL(win, true);
    ImGui_ImplOpenGL3_Init("#version 330");
    GLuint tex[2];
    glGenTextures(2, tex);
    {
      gl::SceneRenderer scene;
      status = scene.Init(s.rig, s.pieces);
      PlayState p;
      p.clip = clip_index;
      p.mode = static_cast<int>(mode);
      p.camera = gl::OrbitCamera::Side(s.rig, w, h);
      if (!o.screenshot.empty()) p.playing = false, p.time_s = o.frame / s.rig.clips[p.clip].fps;
      double last = glfwGetTime();
      for (int n = 1; status.ok() && !glfwWindowShouldClose(win); ++n) {
        glfwPollEvents();
        const double now = glfwGetTime();
        const Clip& clip = s.rig.clips[p.clip];
        if (p.playing) {
          p.time_s += (now - last) * p.speed;
          if (p.time_s >= clip.duration_s())
            p.time_s = p.loop ? std::fmod(p.time_s, clip.duration_s()) : clip.duration_s() - 1e-9;
        }
        last = now;
        int fw = w, fh = h;
        glfwGetFramebufferSize(win, &fw, &fh);
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        HandleInput(win, s, p, fw, fh);
        if (o.screenshot.empty()) Panel(s, p, fw, fh, tex);
        ImGui::Render();
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        scene.Draw(PoseAt(s, p.clip, FrameAt(clip, p.time_s)), p.camera,
                   static_cast<DisplayMode>(p.mode), fw, fh, p.grid);
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (!o.screenshot.empty()) {
          status = WriteImage(o.screenshot, ReadFramebuffer(fw, fh));
          break;
        }
        glfwSwapBuffers(win);
        if (o.exit_after_frames > 0 && n >= o.exit_after_frames) break;
      }
    }
    glDeleteTextures(2, tex);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  glfwDestroyWindow(win);
  glfwTerminate();
  return status;
}

}  // namespace

Status RunViewer(const ViewerOptions& o) {
  int w = 0, h = 0;
  KEYANIM_RETURN_IF_ERROR(ParseViewSize(o.size, &w, &h));
  KEYANIM_ASSIGN_OR_RETURN(DisplayMode mode, ParseMode(o.mode));
  KEYANIM_ASSIGN_OR_RETURN(Scene s, LoadScene(o));
  const int clip = ClipIndex(s.rig, o.animation);
  if (clip < 0) return NotFound(o.file + ": no animation '" + o.animation + "'");
  if (!o.screenshot.empty() && !o.screenshot_window)
    return HeadlessScreenshot(o, s, clip, mode, w, h);
  return RunWindow(o, s, clip, mode, w, h);
}

}  // namespace keyanim
