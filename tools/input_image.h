#pragma once
// Opens an image given on the command line (compare, merge, resume): refuses
// what is not a regular file before OpenImageIO touches it (a FIFO would
// block, /dev/zero never end), and a header whose pixels would not fit the
// input limit (spectral/input_files.h), before any pixel is allocated.

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <filesystem>
#include <memory>

namespace phosphor {

// Never null: a failure throws, naming the file.
std::unique_ptr<OIIO::ImageInput> openInputImage(const std::filesystem::path& path);

// A number of a render's header (phosphor:spp, phosphor:seconds, ...);
// `fallback` when the key is absent (nullptr: an error). A malformed value
// (a hand-edited header) is an error naming the file and the key.
double headerNumber(const OIIO::ImageSpec& spec, const std::filesystem::path& path, const char* key,
                    const char* fallback = nullptr);
// The same, a count: a whole number in [0, 2^53].
std::uint64_t headerCount(const OIIO::ImageSpec& spec, const std::filesystem::path& path, const char* key,
                          const char* fallback = nullptr);

}  // namespace phosphor
