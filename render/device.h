// Embree 3 (Debian 3.13) device and scene handles, RAII. Embree reports errors through a
// callback that cannot throw across its C frames: the callback records the first message and
// check() (called after every Embree call that can fail) throws it as a wc::Error.
#pragma once
#include <embree3/rtcore.h>

#include <mutex>
#include <string>

namespace wc {

class EmbreeDevice {
 public:
  EmbreeDevice();
  ~EmbreeDevice();
  EmbreeDevice(const EmbreeDevice&) = delete;
  EmbreeDevice& operator=(const EmbreeDevice&) = delete;
  RTCDevice get() const { return device_; }
  // Throws wc::Error("embree: <what>: <message>") when Embree reported an error since the last
  // check.
  void check(const char* what) const;

 private:
  static void on_error(void* self, RTCError code, const char* message);
  RTCDevice device_ = nullptr;
  mutable std::mutex mu_;
  mutable std::string error_;
};

// A scene (the frame's top level, or a model's instanced scene): robust traversal (no cracks
// between triangles sharing an edge), dynamic (its water geometry refits).
class EmbreeScene {
 public:
  explicit EmbreeScene(const EmbreeDevice& device, bool dynamic = false);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;
  RTCScene get() const { return scene_; }
  // Attaches a committed geometry; returns its id. The scene holds its own reference.
  unsigned attach(RTCGeometry g);
  void commit();

 private:
  const EmbreeDevice& device_;
  RTCScene scene_ = nullptr;
};

// An owned geometry handle.
class EmbreeGeometry {
 public:
  EmbreeGeometry(const EmbreeDevice& device, RTCGeometryType type);
  ~EmbreeGeometry();
  EmbreeGeometry(const EmbreeGeometry&) = delete;
  EmbreeGeometry& operator=(const EmbreeGeometry&) = delete;
  RTCGeometry get() const { return geom_; }

 private:
  RTCGeometry geom_ = nullptr;
};

}  // namespace wc
