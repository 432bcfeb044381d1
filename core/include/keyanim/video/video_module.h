// Where keyanim_core's video functions run. Everything that decodes, segments
// or writes images and videos (FrameSource::Open, ReadImage, WriteImage,
// ReadMask, WriteVideo, ExtractSilhouettes and segmentation.h's primitives)
// lives in a module of its own, libkeyanim_video.so, which holds OpenCV and
// its video stack (~250 shared libraries, a few hundred milliseconds to load).
// The first call of any of those functions loads it, once per process (it is
// never unloaded); a program that reads no video never loads it.
//
// The module is looked for, in order: at $KEYANIM_VIDEO_MODULE if that is set
// (and only there); beside the executable or shared library holding
// keyanim_core (libkeyanim_plugin.so, keyanim-view, a test); in the build tree
// it was built in.
//
// When it cannot be loaded, the functions that return a Status or Result
// return FailedPrecondition naming their file and the module's path and
// problem; CleanMask and CropSilhouette, which have no error channel, throw
// std::runtime_error with that message.
#pragma once

#include <string>

#include "keyanim/base/status.h"

namespace keyanim {

// Loads the video module now if it is not yet loaded (a host that wants to
// fail early, or to report which module it uses); thread-safe. Returns the
// path it was loaded from, or the one-line error the video functions return.
Result<std::string> LoadVideoModule();

}  // namespace keyanim
