#pragma once
// Every input file Phosphor reads goes through here. What is not a regular
// file is refused before anything reads it: a FIFO blocks forever, a device
// such as /dev/zero never ends, a directory reads as garbage. Reads are
// bounded, so a huge or endless file is an error naming the limit, not an
// exhausted machine. Errors are InputError(path, 0, why).

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace phosphor {

// Limits by kind, generous for real data.
inline constexpr std::uintmax_t kMaxJsonBytes = std::uintmax_t(256) << 20;   // scenes, manifests, results
inline constexpr std::uintmax_t kMaxCsvBytes = std::uintmax_t(64) << 20;     // spectrum tables
inline constexpr std::uintmax_t kMaxMeshBytes = std::uintmax_t(2) << 30;     // OBJ meshes
inline constexpr std::uintmax_t kMaxImageBytes = std::uintmax_t(16) << 30;   // EXR inputs (renders)
inline constexpr std::uintmax_t kMaxTextureBytes = std::uintmax_t(2) << 30;  // textures (see kMaxTextureValues)
// Float values an input image may decode to (width x height x channels).
inline constexpr std::uint64_t kMaxImageValues = std::uint64_t(1) << 31;
// Textures are converted to MIP-mapped float (several copies at once):
// 2^28 values, an 8192 x 8192 RGBA image, keeps that within a few GiB.
inline constexpr std::uint64_t kMaxTextureValues = std::uint64_t(1) << 28;

// The whole file, at most `maxBytes`. `what` names the kind in messages
// ("scene file").
std::string readInputFile(const std::filesystem::path& path, std::string_view what, std::uintmax_t maxBytes);

// For files a library opens itself (OpenImageIO): the same checks, without
// reading.
void requireInputFile(const std::filesystem::path& path, std::string_view what, std::uintmax_t maxBytes);

// An image's decoded size against `maxValues`.
void requireImageSize(const std::filesystem::path& path, long long width, long long height, long long channels,
                      std::uint64_t maxValues = kMaxImageValues);

// FNV-1a, 64 bit: a content hash to notice an edited file, not a
// cryptographic one.
inline constexpr std::uint64_t kFnv1aBasis = 14695981039346656037ull;
std::uint64_t fnv1a64(std::string_view bytes, std::uint64_t h = kFnv1aBasis);
// The hash of the file's bytes (the checks of readInputFile, streamed).
std::uint64_t hashInputFile(const std::filesystem::path& path, std::string_view what, std::uintmax_t maxBytes);
// 16 lower-case hex digits.
std::string hashHex(std::uint64_t h);

}  // namespace phosphor
