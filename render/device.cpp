// Embree device, scene and geometry handles (see device.h).
#include "render/device.h"

#include "core/error.h"

namespace wc {

namespace {
const char* code_name(RTCError code) {
  switch (code) {
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
    default:
      return "unknown error";
  }
}
}  // namespace

EmbreeDevice::EmbreeDevice() {
  device_ = rtcNewDevice(nullptr);
  if (!device_)
    throw Error("embree: cannot create a device: " +
                std::string(code_name(rtcGetDeviceError(nullptr))));
  rtcSetDeviceErrorFunction(device_, &EmbreeDevice::on_error, this);
}

EmbreeDevice::~EmbreeDevice() {
  rtcReleaseDevice(device_);
}

void EmbreeDevice::on_error(void* self, RTCError code, const char* message) {
  auto* d = static_cast<EmbreeDevice*>(self);
  std::lock_guard<std::mutex> lock(d->mu_);
  if (d->error_.empty())
    d->error_ =
        std::string(code_name(code)) + (message && *message ? ": " + std::string(message) : "");
}

void EmbreeDevice::check(const char* what) const {
  std::string e;
  {
    std::lock_guard<std::mutex> lock(mu_);
    e.swap(error_);
  }
  if (!e.empty()) throw Error(std::string("embree: ") + what + ": " + e);
}

EmbreeScene::EmbreeScene(const EmbreeDevice& device, bool dynamic) : device_(device) {
  scene_ = rtcNewScene(device.get());
  device.check("rtcNewScene");
  rtcSetSceneFlags(scene_,
                   RTCSceneFlags(RTC_SCENE_FLAG_ROBUST | (dynamic ? RTC_SCENE_FLAG_DYNAMIC : 0)));
  rtcSetSceneBuildQuality(scene_, dynamic ? RTC_BUILD_QUALITY_LOW : RTC_BUILD_QUALITY_HIGH);
  device.check("rtcSetSceneFlags");
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
}

unsigned EmbreeScene::attach(RTCGeometry g) {
  const unsigned id = rtcAttachGeometry(scene_, g);
  device_.check("rtcAttachGeometry");
  return id;
}

void EmbreeScene::commit() {
  rtcCommitScene(scene_);
  device_.check("rtcCommitScene");
}

EmbreeGeometry::EmbreeGeometry(const EmbreeDevice& device, RTCGeometryType type) {
  geom_ = rtcNewGeometry(device.get(), type);
  device.check("rtcNewGeometry");
}

EmbreeGeometry::~EmbreeGeometry() {
  if (geom_) rtcReleaseGeometry(geom_);
}

}  // namespace wc
