#include "handles.h"

#include <map>
#include <unordered_set>

namespace plb {

namespace {
std::mutex& registry_mutex() {
  static std::mutex m;
  return m;
}
std::unordered_set<const void*>& registry() {
  static std::unordered_set<const void*> r;
  return r;
}

struct ErrorSlot {
  PlbError code = PLB_ERROR_NONE;
  std::string message;
  std::string returned;  // the message handed out by the last take_error
};
thread_local std::map<const void*, ErrorSlot> t_errors;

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
  registry().insert(o);
}

Object* acquire(const void* handle, Tag tag, const char* what) {
  {
    std::lock_guard<std::mutex> g(registry_mutex());
    if (handle && registry().count(handle)) {
      auto* o = static_cast<Object*>(const_cast<void*>(handle));
      if (o->tag == tag) {
        o->refs.fetch_add(1);
        return o;
      }
      record_error(nullptr, PLB_ERROR_INVALID_HANDLE,
                   std::string(what) + ": the handle is of another type");
      return nullptr;
    }
  }
  record_error(nullptr, PLB_ERROR_INVALID_HANDLE,
               std::string(what) + (handle ? ": the handle was released or is not a Plumbago handle"
                                           : ": the handle is NULL"));
  return nullptr;
}

void release_ref(Object* o) {
  if (!o) return;
  bool last = false;
  {
    std::lock_guard<std::mutex> g(registry_mutex());
    if (o->refs.fetch_sub(1) == 1) {
      registry().erase(o);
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
  acquire(handle, tag, what);  // the reference it takes is the retained one
}

void release_handle(const void* handle, Tag tag, const char* what) {
  Object* o = acquire(handle, tag, what);
  if (!o) return;
  release_ref(o);  // the one acquire took
  release_ref(o);  // the caller's
}

void record_error(PlbDeviceImpl* device, PlbError code, const std::string& message) {
  ErrorSlot& slot = t_errors[device];
  if (slot.code == PLB_ERROR_NONE) {
    slot.code = code;
    slot.message = message;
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
  ErrorSlot& slot = t_errors[device];
  PlbError code = slot.code;
  slot.returned = slot.message;
  slot.code = PLB_ERROR_NONE;
  slot.message.clear();
  if (message) *message = slot.returned.c_str();
  return code;
}

void forget_device(PlbDeviceImpl* device) { t_errors.erase(device); }

}  // namespace plb
