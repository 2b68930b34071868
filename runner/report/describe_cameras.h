#pragma once
// `testbed describe cameras MODEL`: the cameras a step's render.camera may
// name, read from the compiled MJCF model.

#include <string>

namespace testbed::runner {

/// `model` is an MJCF file path or the name of a bundled model
/// (models/<name>.xml). One line per camera: its name and the body it is
/// on (world for a fixed camera). Throws std::runtime_error naming the file
/// when it does not exist or does not compile.
std::string DescribeCameras(const std::string& model, bool markdown);

}  // namespace testbed::runner
