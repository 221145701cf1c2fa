# Finds every third-party library once, working around the Debian 12 packaging quirks
# recorded in shared/notes/toolchain.md, so the stage libraries just link imported targets.

find_package(Threads REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(TBB REQUIRED)
find_package(embree 3 REQUIRED)
find_package(OpenEXR 3 REQUIRED)
find_package(TinyGLTF REQUIRED)

# OpenImageIO's exported target names /usr/include/opencv4 even when OpenCV is absent, and
# CMake refuses to generate with a missing include directory: keep only the ones that exist.
find_package(OpenImageIO 2.4 REQUIRED)
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
set(_oiio_existing "")
foreach(_dir IN LISTS _oiio_includes)
  if(EXISTS "${_dir}")
    list(APPEND _oiio_existing "${_dir}")
  endif()
endforeach()
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${_oiio_existing}")

# OpenColorIO's CMake config computes a wrong prefix on Debian; its pkg-config file is right.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OCIO REQUIRED IMPORTED_TARGET OpenColorIO>=2.1)
if(NOT TARGET OpenColorIO::OpenColorIO)
  add_library(OpenColorIO::OpenColorIO INTERFACE IMPORTED)
  target_link_libraries(OpenColorIO::OpenColorIO INTERFACE PkgConfig::OCIO)
endif()

if(LIONDANCE_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(LIONDANCE_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()
