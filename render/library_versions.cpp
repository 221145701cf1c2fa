#include "render/library_versions.h"

#include <embree3/rtcore.h>

#include <OpenColorIO/OpenColorIO.h>
#include <OpenEXR/OpenEXRConfig.h>
#include <oneapi/tbb/version.h>

#include <stdexcept>

#include "core/image_io.h"

namespace liondance::render {

namespace {

std::string dotted(long packed, int digits_per_part) {
  long base = 1;
  for (int i = 0; i < digits_per_part; ++i)
    base *= 10;
  return std::to_string(packed / (base * base)) + "." + std::to_string(packed / base % base) + "." +
         std::to_string(packed % base);
}

std::string embree_version() {
  RTCDevice device = rtcNewDevice("verbose=0");
  if (!device) throw std::runtime_error("Embree: cannot create a device");
  long packed = long(rtcGetDeviceProperty(device, RTC_DEVICE_PROPERTY_VERSION));
  rtcReleaseDevice(device);
  return dotted(packed, 2);  // Embree packs 3.13.5 as 31305
}

}  // namespace

std::vector<std::pair<std::string, std::string>> library_versions() {
  return {
      {"Embree", embree_version()},
      {"OpenEXR", OPENEXR_VERSION_STRING},
      {"OpenImageIO", image_io::codec().version()},  // loads the plugin
      {"OpenColorIO", OCIO_NAMESPACE::GetVersion()},
      {"oneTBB", TBB_runtime_version()},
  };
}

}  // namespace liondance::render
