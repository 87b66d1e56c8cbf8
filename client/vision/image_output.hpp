#pragma once

#include <CLI/CLI.hpp>

namespace naoxcs::vision {

/// A validator for a flag naming an image file the program will write (a saved camera frame):
/// OpenCV must have an encoder for its extension and its folder must exist and be writable, so a
/// bad name is a usage error (exit 2) before the program moves a head or renders anything.
CLI::Validator ImageFileToWrite();

}  // namespace naoxcs::vision
