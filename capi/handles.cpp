#include "handles.h"

#include <map>
#include <cstdint>
#include <unordered_map>

namespace plb {

namespace {
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
// Live objects by handle.
std::unordered_map<const void*, Object*>& registry() {
  static std::unordered_map<const void*, Object*> r;
  return r;
}
// The next handle: odd multiples of 8 from a counter that is never reset (2^60 handles before
// it would wrap), so no handle is NULL, none is reused, and none is a heap address (those are
// 16-byte aligned).
uint64_t g_next_handle = 1;

struct ErrorSlot {
  PlbError code = PLB_ERROR_NONE;
  std::string message;
  std::string returned;  // the message handed out by the last take_error
};
// This thread's error slots, by the device's handle token (never reused), not its address: a
// device freed on one thread while another thread holds an unread error for it would hand that
// error to a new device made at the same address. The map is a thread_local with a destructor, destroyed when the
// thread ends (for the main thread: at exit, before static objects): a device released after
// that (a static C++ wrapper object, an atexit handler) must not touch it. The flag and pointer
// are trivially destructible, so they stay readable to the very end of the thread.
using ErrorMap = std::map<const void*, ErrorSlot>;
const void* slot_key(const PlbDeviceImpl* device) { return device ? device->handle : nullptr; }
thread_local ErrorMap* t_errors_ptr = nullptr;
thread_local bool t_errors_gone = false;
struct ErrorMapOwner {
  ErrorMap map;
  ErrorMapOwner() { t_errors_ptr = &map; }
  ~ErrorMapOwner() {
    t_errors_ptr = nullptr;
    t_errors_gone = true;
  }
};
// The map, or nullptr once the thread's thread_local objects are being destroyed.
ErrorMap* thread_errors() {
  if (t_errors_gone) return nullptr;
  static thread_local ErrorMapOwner owner;
  return t_errors_ptr;
}

std::mutex g_callback_mutex;
PlbErrorFunction g_callback = nullptr;
void* g_callback_user = nullptr;
}  // namespace

void set_global_error_function(PlbErrorFunction f, void* user) {
  std::lock_guard<std::mutex> g(g_callback_mutex);
  g_callback = f;
  g_callback_user = user;
}

void register_object(Object* o) {
  std::lock_guard<std::mutex> g(registry_mutex());
  o->handle = reinterpret_cast<const void*>(uintptr_t((g_next_handle++ << 4) | 8));
  registry()[o->handle] = o;
}

Object* acquire(const void* handle, Tag tag, const char* what) {
  bool wrong_type = false;
  {
    std::lock_guard<std::mutex> g(registry_mutex());
    const auto it = handle ? registry().find(handle) : registry().end();
    if (it != registry().end()) {
      Object* o = it->second;
      if (o->tag == tag) {
        o->refs.fetch_add(1);
        return o;
      }
      wrong_type = true;
    }
  }
  // recorded outside the registry lock: the error callback may call back into the API
  record_error(nullptr, PLB_ERROR_INVALID_HANDLE,
               std::string(what) + (wrong_type ? ": the handle is of another type"
                                    : handle   ? ": the handle was released or is not a Plumbago handle"
                                               : ": the handle is NULL"));
  return nullptr;
}

void release_ref(Object* o) {
  if (!o) return;
  bool last = false;
  {
    std::lock_guard<std::mutex> g(registry_mutex());
    if (o->refs.fetch_sub(1) == 1) {
      registry().erase(o->handle);  // gone already if the user released it
      last = true;
    }
  }
  if (!last) return;
  // An object drops its device reference after it is gone.
  PlbDeviceImpl* owner = nullptr;
  if (o->tag == Tag::Pencil) owner = static_cast<PlbPencilImpl*>(o)->owner;
  if (o->tag == Tag::Paper) owner = static_cast<PlbPaperImpl*>(o)->owner;
  if (o->tag == Tag::Batch) owner = static_cast<PlbBatchImpl*>(o)->owner;
  if (o->tag == Tag::Device) forget_device(static_cast<PlbDeviceImpl*>(o));
  delete o;
  release_ref(owner);
}

void retain_handle(const void* handle, Tag tag, const char* what) {
  Object* o = acquire(handle, tag, what);  // the reference it takes is the retained one
  if (!o) return;
  std::lock_guard<std::mutex> g(registry_mutex());
  ++o->user_refs;
}

void release_handle(const void* handle, Tag tag, const char* what) {
  Object* o = acquire(handle, tag, what);
  if (!o) return;
  {
    // the user's last release ends the handle, even while objects made from it keep the
    // object alive: a second release of it is then an invalid handle, not a use after free
    std::lock_guard<std::mutex> g(registry_mutex());
    if (--o->user_refs == 0) registry().erase(o->handle);
  }
  release_ref(o);  // the one acquire took
  release_ref(o);  // the caller's
}

void record_error(PlbDeviceImpl* device, PlbError code, const std::string& message) {
  if (ErrorMap* errors = thread_errors()) {  // else the thread is ending: the callback still sees it
    ErrorSlot& slot = (*errors)[slot_key(device)];
    if (slot.code == PLB_ERROR_NONE) {
      slot.code = code;
      slot.message = message;
    }
  }
  PlbErrorFunction f = nullptr;
  void* user = nullptr;
  if (device) {
    std::lock_guard<std::mutex> g(device->callback_mutex);
    f = device->callback;
    user = device->callback_user;
  } else {
    std::lock_guard<std::mutex> g(g_callback_mutex);
    f = g_callback;
    user = g_callback_user;
  }
  if (f) f(user, code, message.c_str());
}

PlbError take_error(PlbDeviceImpl* device, const char** message) {
  ErrorMap* errors = thread_errors();
  if (!errors) {  // the thread is ending: nothing was recorded since
    if (message) *message = "";
    return PLB_ERROR_NONE;
  }
  ErrorSlot& slot = (*errors)[slot_key(device)];
  PlbError code = slot.code;
  slot.returned = slot.message;
  slot.code = PLB_ERROR_NONE;
  slot.message.clear();
  if (message) *message = slot.returned.c_str();
  return code;
}

void forget_device(PlbDeviceImpl* device) {
  if (ErrorMap* errors = thread_errors()) errors->erase(slot_key(device));
}

}  // namespace plb
