// The shape of every C entry point, in one place: acquire the handles in order (a bad one ends
// the call: PLB_ERROR_INVALID_HANDLE, or the function's failure value), run the body (one call
// into lib/) inside try, and turn what it throws into a recorded error and the failure value.
// Errors go to the device of the paper, else the batch, else the pencil, else the device.
#pragma once
#include <cmath>
#include <new>
#include <string>
#include <tuple>
#include <type_traits>

#include "core/errors.h"
#include "handles.h"

namespace plb::capi {

// A reference held for the duration of one call.
template <class T>
class Ref {
 public:
  Ref(const void* handle, const char* what) : p_(static_cast<T*>(acquire(handle, T::kTag, what))) {}
  ~Ref() { release_ref(p_); }
  Ref(const Ref&) = delete;
  Ref& operator=(const Ref&) = delete;
  explicit operator bool() const { return p_ != nullptr; }
  T* get() const { return p_; }

 private:
  T* p_;
};

// A handle that may be NULL (the body then gets a null pointer).
template <class T>
struct Maybe {
  T* handle;
};
template <class T>
Maybe<T> maybe(T* handle) { return {handle}; }

// The value a failed call returns: the code for PlbError functions, else `bad`.
template <class R>
R failure(PlbError code, R bad) {
  if constexpr (std::is_same_v<R, PlbError>) {
    (void)bad;
    return code;
  } else {
    (void)code;
    return bad;
  }
}

// Runs body; what it throws is recorded on dev and becomes the failure value.
template <class R, class F>
R guarded(PlbDeviceImpl* dev, R bad, F&& body) {
  try {
    return body();
  } catch (const Error& e) {
    record_error(dev, e.code(), e.what());
    return failure(e.code(), bad);
  } catch (const std::bad_alloc&) {
    record_error(dev, PLB_ERROR_OUT_OF_MEMORY, "out of host memory");
    return failure(PLB_ERROR_OUT_OF_MEMORY, bad);
  } catch (const std::exception& e) {
    record_error(dev, PLB_ERROR_UNKNOWN, std::string("internal error: ") + e.what());
    return failure(PLB_ERROR_UNKNOWN, bad);
  } catch (...) {
    record_error(dev, PLB_ERROR_UNKNOWN, "internal error");
    return failure(PLB_ERROR_UNKNOWN, bad);
  }
}

namespace detail {

// Where errors go: the owner of the highest-ranked object acquired so far.
struct Sink {
  PlbDeviceImpl* dev = nullptr;
  int rank = -1;
  Sink with(PlbDeviceImpl* d) const { return rank < 0 ? Sink{d, 0} : *this; }
  template <class T>
  Sink with(T* o) const {
    const int r = std::is_same_v<T, PlbPaperImpl> ? 3 : std::is_same_v<T, PlbBatchImpl> ? 2 : 1;
    return r > rank ? Sink{o->owner, r} : *this;
  }
};

template <class R, class F, class Args>
R step(const char*, R bad, F& body, Sink sink, Args args) {
  return guarded(sink.dev, bad, [&] { return std::apply(body, args); });
}

template <class R, class F, class Args, class T, class... Rest>
R step(const char* fn, R bad, F& body, Sink sink, Args args, T* handle, Rest... rest) {
  Ref<T> ref(handle, fn);
  if (!ref) return failure(PLB_ERROR_INVALID_HANDLE, bad);
  return step(fn, bad, body, sink.with(ref.get()), std::tuple_cat(args, std::tuple<T&>(*ref.get())), rest...);
}

template <class R, class F, class Args, class T, class... Rest>
R step(const char* fn, R bad, F& body, Sink sink, Args args, Maybe<T> m, Rest... rest) {
  if (!m.handle) return step(fn, bad, body, sink, std::tuple_cat(args, std::tuple<T*>(nullptr)), rest...);
  Ref<T> ref(m.handle, fn);
  if (!ref) return failure(PLB_ERROR_INVALID_HANDLE, bad);
  return step(fn, bad, body, sink.with(ref.get()), std::tuple_cat(args, std::tuple<T*>(ref.get())), rest...);
}

}  // namespace detail

// An entry point that returns a value: body(objects...) -> R; `bad` on failure.
template <class R, class F, class... H>
R value(const char* fn, R bad, F&& body, H... handles) {
  return detail::step(fn, bad, body, detail::Sink{}, std::tuple<>(), handles...);
}

// An entry point that returns PlbError: body(objects...) returns nothing.
template <class F, class... H>
PlbError code(const char* fn, F&& body, H... handles) {
  auto run = [&](auto&&... objects) {
    body(objects...);
    return PLB_ERROR_NONE;
  };
  return value(fn, PLB_ERROR_NONE, run, handles...);
}

// A new default object of the device (pencils, batches).
template <class T>
T* new_object(const char* fn, PlbDeviceImpl* device) {
  return value(fn, (T*)nullptr, [](PlbDeviceImpl& dev) { return publish(std::make_unique<T>(), &dev); }, device);
}

// A parameter or property name, checked.
inline std::string checked_name(const char* name) {
  if (!name) fail(PLB_ERROR_INVALID_ARGUMENT, "the parameter name is NULL");
  return name;
}

// As value() and code(), with the lock of the last handle's object held around body.
template <class R, class F, class... H>
R locked_value(const char* fn, R bad, F&& body, H... handles) {
  auto run = [&](auto&... objects) -> decltype(auto) {
    auto& last = std::get<sizeof...(objects) - 1>(std::tie(objects...));
    std::lock_guard<std::mutex> g(last.mutex);
    return body(objects...);
  };
  return value(fn, bad, run, handles...);
}
template <class F, class... H>
PlbError locked(const char* fn, F&& body, H... handles) {
  return locked_value(fn, PLB_ERROR_NONE, [&](auto&... objects) {
    body(objects...);
    return PLB_ERROR_NONE;
  }, handles...);
}

// A paper call: body(paper, objects...) under the paper's lock; the other handles are
// acquired before the paper's.
template <class F, class... H>
PlbError paper_call(const char* fn, PlbPaperImpl* h, F&& body, H... first) {
  return locked(fn, [&](auto&... objects) {
    body(*std::get<sizeof...(H)>(std::tie(objects...)).paper, objects...);
  }, first..., h);
}

// Sets one pending parameter: set(object, name) under the object's lock.
template <class T, class F>
PlbError set_param(const char* fn, T* handle, const char* name, F&& set) {
  return locked(fn, [&](T& o) { set(o, checked_name(name)); }, handle);
}

// Strings returned to C, one buffer per kind, each valid until the next call of its kind on
// this thread.
enum class Text { Device, Paper, Chart, ReportJSON, CacheFolder };
template <Text kind>
std::string& text_buffer() {
  static thread_local std::string t;
  return t;
}
template <Text kind>
const char* returned(std::string s) {
  std::string& t = text_buffer<kind>();
  t = std::move(s);
  return t.c_str();
}

}  // namespace plb::capi

// plbRetain<Name> and plbRelease<Name>: the handle's reference count.
#define PLB_RETAIN_RELEASE(Name)                                                                       \
  PLB_API void plbRetain##Name(Plb##Name h) { plb::retain_handle(h, plb::Tag::Name, "plbRetain" #Name); } \
  PLB_API void plbRelease##Name(Plb##Name h) { plb::release_handle(h, plb::Tag::Name, "plbRelease" #Name); }
