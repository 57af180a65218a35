// The objects behind the C handles, their registry (so NULL, released and wrong-type handles
// are caught, never dereferenced) and the per-thread error state.
#pragma once
#include <atomic>
#include <memory>
#include <mutex>
#include <string>

#include "model/dab.h"
#include "device/device.h"
#include "device/paper.h"
#include "plumbago/plumbago.h"

namespace plb {

enum class Tag : uint32_t { Device = 0x50444556, Pencil = 0x5050454e, Paper = 0x50504150, Batch = 0x50424154 };

struct Object {
  explicit Object(Tag t) : tag(t) {}
  virtual ~Object() = default;
  Tag tag;
  std::atomic<int> refs{1};
  // The value the C API hands out for this object: a token from a 64-bit counter, never an
  // address and never reused, so a released handle stays invalid even when the memory is
  // reused by a new object (set by register_object).
  const void* handle = nullptr;
  // The user's references (plbRetain/plbRelease, under the registry lock): at 0 the handle is
  // gone for the user, though objects made from it may keep the object alive (refs).
  int user_refs = 1;
};

}  // namespace plb

struct PlbDeviceImpl : plb::Object {
  static constexpr plb::Tag kTag = plb::Tag::Device;
  PlbDeviceImpl() : Object(kTag) {}
  std::shared_ptr<plb::Device> device;
  std::mutex callback_mutex;
  PlbErrorFunction callback = nullptr;
  void* callback_user = nullptr;
};

// Each object keeps its device handle alive (released with the object) and has its own lock.
template <plb::Tag T>
struct PlbOwnedImpl : plb::Object {
  static constexpr plb::Tag kTag = T;
  PlbOwnedImpl() : Object(T) {}
  PlbDeviceImpl* owner = nullptr;
  std::mutex mutex;
};

struct PlbPencilImpl : PlbOwnedImpl<plb::Tag::Pencil> {
  plb::Pencil pencil;
};

struct PlbPaperImpl : PlbOwnedImpl<plb::Tag::Paper> {
  std::unique_ptr<plb::Paper> paper;
};

struct PlbBatchImpl : PlbOwnedImpl<plb::Tag::Batch> {
  plb::DabBatch batch;
};

namespace plb {

// Registers a new object as live and gives it its handle.
void register_object(Object* o);
// The C handle of a registered object, typed as the API's handle type.
template <class T>
T* handle_of(T* o) {
  return static_cast<T*>(const_cast<void*>(o->handle));
}
// Registers a new object of the device; it holds a reference to the device until it is freed.
// Returns its handle.
template <class T>
T* publish(std::unique_ptr<T> o, PlbDeviceImpl* device) {
  o->owner = device;
  device->refs.fetch_add(1);
  register_object(o.get());
  return handle_of(o.release());
}
// Returns o as T if it is a live object with T's tag, else records PLB_ERROR_INVALID_HANDLE
// and returns nullptr. The registry lock is held while the reference is taken, so a handle
// cannot be freed between the check and its use.
Object* acquire(const void* handle, Tag tag, const char* what);
// Drops the reference that acquire() took.
void release_ref(Object* o);
// The user's plbRetain* / plbRelease*.
void retain_handle(const void* handle, Tag tag, const char* what);
void release_handle(const void* handle, Tag tag, const char* what);

// Records an error for this thread (first unqueried one wins) and calls the callback.
void record_error(PlbDeviceImpl* device, PlbError code, const std::string& message);
// Returns and clears this thread's error for the device (nullptr: device-less errors).
PlbError take_error(PlbDeviceImpl* device, const char** message);
// Sets the callback for errors that have no device (NULL handles, failed device creation).
void set_global_error_function(PlbErrorFunction f, void* user);
// Forgets a freed device's per-thread slot (on this thread).
void forget_device(PlbDeviceImpl* device);

}  // namespace plb
