// The viewer's state between frames and its Dear ImGui windows: the
// "keyanim" panel (what plays, display, timeline, the ten sliders), the
// console window, and the keyboard / mouse shortcuts. Private to viewer/.
#pragma once

#include <glad/gl.h>

#include <string>
#include <vector>

#include "keyanim/video/image.h"
#include "keyanim/viewer/console.h"
#include "keyanim/viewer/mask_track.h"
#include "keyanim/viewer/playback.h"
#include "keyanim/viewer/viewer_host.h"
#include "scene_renderer.h"

namespace keyanim::viewer {

// The scene as the viewer holds it: the host (rig, animation, nodes, time)
// and what is not part of the plugin API's scene.
struct ViewerScene {
  ViewerHost* host = nullptr;
  Console* console = nullptr;
  TenParameterScene ten;
  std::vector<Image> video, silhouettes;  // frame-synced insets
  std::vector<int> file_keys;             // keys.json beside a rig file
  // The `keyanim silhouettes` folder the insets come from ("" = none): the
  // masks and confidence of the overlay are read from it when it is turned on.
  std::string silhouettes_dir;
  MaskTrack masks;
  bool show_masks = false;  // the mask overlay on the video inset
};

struct PlayState {
  std::vector<PlaybackSource> sources;  // re-listed every frame
  int source = 0;
  bool pinned = false;  // the user picked `source`; dropped when the list changes
  double speed = 1.0;
  bool playing = true, loop = true, grid = true;
  int mode = 0;  // gl::DisplayMode
  gl::OrbitCamera camera;
  // Console window.
  bool show_console = true;
  std::string input;
  bool focus_input = true;
  size_t seen_lines = 0;        // scroll to the bottom when more lines arrive
  std::string last_pose_error;  // shown once in the console, not every frame
  // The video inset as last composited (VideoInset), kept while its frame and
  // the overlay's switch stay the same: a paused window composites nothing.
  std::vector<Image> inset;
  int inset_frame = -1;
  bool inset_masks = false;
  size_t inset_video = 0;  // s.video.size() then (the console may load another)
};

// Re-lists the sources and picks the one to play (the best, unless pinned).
void UpdateSources(ViewerScene& s, PlayState& p);
const PlaybackSource& CurrentSource(const PlayState& p);
int CurrentFrame(const ViewerScene& s, const PlayState& p);
// Advances the host's time by `dt` seconds of playback (wraps or stops at the end).
void AdvanceTime(ViewerScene& s, PlayState& p, double dt);

// `tex`: the insets' textures (video, confidence strip, silhouette).
void Panel(ViewerScene& s, PlayState& p, int w, int h, GLuint tex[3]);
void ConsoleWindow(ViewerScene& s, PlayState& p, int w, int h);
// Space, arrows, F, M, Ctrl+Z / Ctrl+Shift+Z (outside text input); drag, wheel.
void HandleInput(ViewerScene& s, PlayState& p, int w, int h);

}  // namespace keyanim::viewer
