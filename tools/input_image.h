#pragma once
// Opens an image given on the command line (compare, merge, resume): refuses
// what is not a regular file before OpenImageIO touches it (a FIFO would
// block, /dev/zero never end), and a header whose pixels would not fit the
// input limit (spectral/input_files.h), before any pixel is allocated.

#include <OpenImageIO/imageio.h>

#include <filesystem>
#include <memory>

namespace phosphor {

// Never null: a failure throws, naming the file.
std::unique_ptr<OIIO::ImageInput> openInputImage(const std::filesystem::path& path);

}  // namespace phosphor
