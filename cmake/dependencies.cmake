# Every third-party dependency, from Debian 12 packages (see setup.sh).
# OpenColorIO and OpenImageIO come through pkg-config: Debian's CMake configs
# for them are broken (../shared/PITFALLS.md).
find_package(PkgConfig REQUIRED)
find_package(embree 3 REQUIRED)           # target: embree
find_package(OpenEXR 3 REQUIRED)          # OpenEXR::OpenEXR
find_package(Imath 3 REQUIRED)            # Imath::Imath
find_package(TBB REQUIRED)                # TBB::tbb
find_package(glm REQUIRED)                # glm::glm
find_package(nlohmann_json 3 REQUIRED)    # nlohmann_json::nlohmann_json
find_package(fmt REQUIRED)                # fmt::fmt
find_package(CLI11 REQUIRED)              # CLI11::CLI11
find_package(tinyobjloader REQUIRED)      # tinyobjloader::tinyobjloader
find_package(PNG REQUIRED)                # PNG::PNG (the previews)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO>=2.4)
if(PHOSPHOR_BUILD_TESTS)
  find_package(GTest REQUIRED)            # GTest::gtest GTest::gtest_main
endif()
