#include "viewer_ui.h"

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "frame_image.h"
#include "segmentation_inset.h"

namespace keyanim::viewer {

namespace {

// The frame of time `t` (frames) in a source of `n` frames.
int FrameOf(double t, int n) {
  return std::clamp(static_cast<int>(std::floor(t + 1e-6)), 0, std::max(n - 1, 0));
}

void SetFrame(ViewerScene& s, PlayState& p, int frame) {
  s.host->SetCurrentTime(frame);
  p.playing = false;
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
void TenParameterSliders(ViewerScene& s, PlayState& p, int frame) {
  TenParameterScene& t = s.ten;
  if (CurrentSource(p).kind != SourceKind::kTenParameters || frame >= t.edited.rows()) return;
  if (!ImGui::CollapsingHeader("10 parameters", ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextDisabled("edits frame %d (the file is not changed)", frame);
  const char* names[6] = {"pelvis tx", "pelvis ty", "pelvis tz",
                          "pelvis rx", "pelvis ry", "pelvis rz"};
  const Eigen::MatrixXd& file = t.params.params;
  const double size = s.host->GetRig()->Size();
  for (int c = 0; c < t.edited.cols(); ++c) {
    float lo = -180, hi = 180;
    if (c < 3) {
      lo = static_cast<float>(file(frame, c) - size);
      hi = static_cast<float>(file(frame, c) + size);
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

void SourceCombo(PlayState& p) {
  if (!ImGui::BeginCombo("animation", CurrentSource(p).label.c_str())) return;
  for (size_t i = 0; i < p.sources.size(); ++i)
    if (ImGui::Selectable(p.sources[i].label.c_str(), static_cast<int>(i) == p.source))
      p.source = static_cast<int>(i), p.pinned = true;
  ImGui::EndCombo();
}

// The video (with the mask overlay and its confidence strip when on), then
// the silhouette.
void Insets(ViewerScene& s, PlayState& p, int frame, GLuint tex[3]) {
  const float iw = 340.0f;
  if (frame != p.inset_frame || s.show_masks != p.inset_masks || s.video.size() != p.inset_video) {
    p.inset = VideoInset(s, frame, static_cast<int>(iw));
    p.inset_frame = frame, p.inset_masks = s.show_masks, p.inset_video = s.video.size();
  }
  std::vector<const Image*> images;
  for (const Image& im : p.inset) images.push_back(&im);
  if (!s.silhouettes.empty())
    images.push_back(&s.silhouettes[std::min<size_t>(frame, s.silhouettes.size() - 1)]);
  if (!s.video.empty()) {
    bool on = s.show_masks;
    if (ImGui::Checkbox("mask overlay (M)", &on)) {
      const Status st = SetMaskOverlay(s, on);
      if (!st.ok()) s.console->AddLine(ConsoleLine::Kind::kError, "error: masks: " + st.message());
    }
  }
  for (size_t k = 0; k < images.size() && k < 3; ++k) {
    const Image& im = *images[k];
    gl::UploadTexture(tex[k], im);
    const float ih = iw * im.height / std::max(im.width, 1);
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(tex[k])), ImVec2(iw, ih));
  }
}

ImVec4 LineColour(ConsoleLine::Kind kind) {
  switch (kind) {
    case ConsoleLine::Kind::kCommand:
      return ImVec4(0.55f, 0.75f, 1.0f, 1.0f);
    case ConsoleLine::Kind::kInfo:
      return ImVec4(0.7f, 0.7f, 0.7f, 1.0f);
    case ConsoleLine::Kind::kWarning:
      return ImVec4(1.0f, 0.8f, 0.3f, 1.0f);
    case ConsoleLine::Kind::kError:
      return ImVec4(1.0f, 0.4f, 0.4f, 1.0f);
    case ConsoleLine::Kind::kResult:
      break;
  }
  return ImVec4(0.95f, 0.95f, 0.95f, 1.0f);
}

// Up / down in the input line walk the console's history.
int HistoryCallback(ImGuiInputTextCallbackData* data) {
  auto* console = static_cast<Console*>(data->UserData);
  if (data->EventFlag != ImGuiInputTextFlags_CallbackHistory) return 0;
  const std::string text =
      data->EventKey == ImGuiKey_UpArrow ? console->HistoryPrev() : console->HistoryNext();
  data->DeleteChars(0, data->BufTextLen);
  data->InsertChars(0, text.c_str());
  return 0;
}

}  // namespace

const PlaybackSource& CurrentSource(const PlayState& p) { return p.sources[p.source]; }

int CurrentFrame(const ViewerScene& s, const PlayState& p) {
  return FrameOf(s.host->CurrentTime(), CurrentSource(p).num_frames);
}

void UpdateSources(ViewerScene& s, PlayState& p) {
  std::vector<PlaybackSource> sources =
      ListSources(*s.host, s.ten, s.host->rig_version(), s.file_keys,
                  static_cast<int>(std::max(s.video.size(), s.silhouettes.size())));
  if (sources.empty()) sources.push_back(PlaybackSource{});  // no rig: an empty scene
  bool same = sources.size() == p.sources.size();
  for (size_t i = 0; same && i < sources.size(); ++i) same = sources[i].label == p.sources[i].label;
  p.sources = std::move(sources);
  if (!same) p.pinned = false;  // a new node, animation or rig: play the best again
  if (!p.pinned) p.source = 0;
}

void AdvanceTime(ViewerScene& s, PlayState& p, double dt) {
  if (!p.playing) return;
  const PlaybackSource& src = CurrentSource(p);
  const double n = std::max(src.num_frames, 1);
  double t = s.host->CurrentTime() + dt * src.fps * p.speed;
  if (t >= n) t = p.loop ? std::fmod(t, n) : n - 1;
  s.host->SetCurrentTime(t);
}

void Panel(ViewerScene& s, PlayState& p, int w, int h, GLuint tex[3]) {
  const PlaybackSource& src = CurrentSource(p);
  const Rig* rig = s.host->GetRig();
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("keyanim");
  if (rig == nullptr) {
    ImGui::TextUnformatted("no rig: type kaLoadRig FILE in the console");
    ImGui::Checkbox("console", &p.show_console);
    ImGui::End();
    return;
  }
  ImGui::Text("%s", std::filesystem::path(rig->source_path).filename().c_str());
  SourceCombo(p);
  const char* modes[] = {"skinned mesh", "pieces", "ellipsoids", "skeleton"};
  ImGui::Combo("display", &p.mode, modes, 4);
  if (ImGui::Button(p.playing ? "pause" : "play")) p.playing = !p.playing;
  ImGui::SameLine();
  ImGui::Checkbox("loop", &p.loop);
  ImGui::SameLine();
  ImGui::Checkbox("grid", &p.grid);
  ImGui::SameLine();
  ImGui::Checkbox("console", &p.show_console);
  float speed = static_cast<float>(p.speed);
  if (ImGui::SliderFloat("speed", &speed, 0.05f, 4.0f, "%.2fx")) p.speed = speed;
  int frame = CurrentFrame(s, p);
  // The timeline: scrubbing sets the host's time (not undoable, as in a DCC).
  const float timeline_w = ImGui::CalcItemWidth();
  if (ImGui::SliderInt("frame", &frame, 0, std::max(src.num_frames - 1, 0))) SetFrame(s, p, frame);
  KeyMarkers(src.key_frames, src.num_frames, timeline_w);
  if (!src.key_frames.empty()) {
    ImGui::TextUnformatted("keys:");
    for (int k : src.key_frames) {
      ImGui::SameLine();
      if (ImGui::SmallButton(std::to_string(k).c_str()) && k < src.num_frames)
        SetFrame(s, p, k), frame = k;
    }
  }
  TenParameterSliders(s, p, frame);
  if (ImGui::Button("side view")) p.camera = gl::OrbitCamera::Side(*rig, w, h);
  ImGui::SameLine();
  ImGui::TextDisabled("space play, arrows step, F frame");
  ImGui::TextDisabled("M masks, Ctrl+Z undo, Ctrl+Shift+Z redo, ` console");
  Insets(s, p, frame, tex);
  ImGui::End();
}

void ConsoleWindow(ViewerScene& s, PlayState& p, int w, int h) {
  if (!p.show_console) return;
  const float cw = std::min(760.0f, w - 20.0f), ch = std::min(260.0f, h * 0.45f);
  ImGui::SetNextWindowPos(ImVec2(w - cw - 10, h - ch - 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(cw, ch), ImGuiCond_FirstUseEver);
  if (!ImGui::Begin("console", &p.show_console)) {
    ImGui::End();
    return;
  }
  Console& c = *s.console;
  const float footer = ImGui::GetStyle().ItemSpacing.y + ImGui::GetFrameHeightWithSpacing();
  ImGui::BeginChild("scrollback", ImVec2(0, -footer), false, ImGuiWindowFlags_HorizontalScrollbar);
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(c.lines().size()));
  while (clipper.Step())
    for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
      const ConsoleLine& line = c.lines()[i];
      ImGui::PushStyleColor(ImGuiCol_Text, LineColour(line.kind));
      ImGui::TextUnformatted(line.text.c_str());
      ImGui::PopStyleColor();
    }
  if (c.lines().size() != p.seen_lines) ImGui::SetScrollHereY(1.0f);
  p.seen_lines = c.lines().size();
  ImGui::EndChild();
  ImGui::Separator();
  const ImGuiInputTextFlags flags =
      ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_CallbackHistory;
  ImGui::SetNextItemWidth(-170);
  if (ImGui::InputTextWithHint("##input", "command (help lists them)", &p.input, flags,
                               &HistoryCallback, &c)) {
    // Errors are in the scrollback already.
    (void)c.Submit(p.input);
    p.input.clear();
    p.focus_input = true;
  }
  ImGui::SetItemDefaultFocus();
  if (p.focus_input) ImGui::SetKeyboardFocusHere(-1);
  p.focus_input = false;
  ImGui::SameLine();
  ImGui::BeginDisabled(!c.CanUndo());
  if (ImGui::Button("undo")) (void)c.Undo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!c.CanRedo());
  if (ImGui::Button("redo")) (void)c.Redo();
  ImGui::EndDisabled();
  ImGui::SameLine();
  if (ImGui::Button("clear")) c.ClearLines();
  ImGui::End();
}

void HandleInput(ViewerScene& s, PlayState& p, int w, int h) {
  ImGuiIO& io = ImGui::GetIO();
  const int n = std::max(CurrentSource(p).num_frames, 1);
  if (!io.WantCaptureKeyboard) {
    // Ctrl+Z / Ctrl+Shift+Z: the console's undo queue. Inside the input
    // line they are the text field's own undo instead.
    if (io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Z, false))
      (void)(io.KeyShift ? s.console->Redo() : s.console->Undo());
    if (ImGui::IsKeyPressed(GLFW_KEY_GRAVE_ACCENT, false)) p.show_console = !p.show_console;
    if (!io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_M, false)) {
      const Status st = SetMaskOverlay(s, !s.show_masks);
      if (!st.ok()) s.console->AddLine(ConsoleLine::Kind::kError, "error: masks: " + st.message());
    }
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Space))) p.playing = !p.playing;
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_RightArrow)))
      SetFrame(s, p, (CurrentFrame(s, p) + 1) % n);
    if (ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_LeftArrow)))
      SetFrame(s, p, (CurrentFrame(s, p) + n - 1) % n);
    const Rig* rig = s.host->GetRig();
    if (rig != nullptr && !io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_F)) {
      const gl::OrbitCamera side = gl::OrbitCamera::Side(*rig, w, h);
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
}

}  // namespace keyanim::viewer
