#pragma once
// Bad input is reported as a value: Expected<T> holds either a T or an Error whose message names
// the file, the offset or key, and what was expected. Programmer errors use SI_CHECK (core/check.h).

#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace si {

struct Error {
  std::string message;
};

// Thrown inside parsers only, and turned into an Error at the loader's boundary (see Capture()).
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

template <class T>
class [[nodiscard]] Expected {
 public:
  Expected(T value) : data_(std::move(value)) {}      // NOLINT(google-explicit-constructor)
  Expected(Error error) : data_(std::move(error)) {}  // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool ok() const { return data_.index() == 0; }
  explicit operator bool() const { return ok(); }

  // Accessing the wrong alternative is a programmer error and throws std::logic_error.
  [[nodiscard]] T& value() & { return Get(); }
  [[nodiscard]] const T& value() const& { return const_cast<Expected*>(this)->Get(); }
  [[nodiscard]] T&& value() && { return std::move(Get()); }
  T* operator->() { return &Get(); }
  const T* operator->() const { return &const_cast<Expected*>(this)->Get(); }
  T& operator*() & { return Get(); }
  const T& operator*() const& { return const_cast<Expected*>(this)->Get(); }

  [[nodiscard]] const Error& error() const {
    if (ok()) throw std::logic_error("Expected::error() called on a value");
    return std::get<1>(data_);
  }

 private:
  T& Get() {
    if (!ok()) throw std::logic_error("Expected::value() called on an error: " + std::get<1>(data_).message);
    return std::get<0>(data_);
  }
  std::variant<T, Error> data_;
};

// Expected<void>: success or an Error.
struct Ok {};
using Status = Expected<Ok>;

// Runs `fn` and turns an InputError it throws into an Error value.
template <class Fn>
auto Capture(Fn&& fn) -> Expected<decltype(fn())> {
  try {
    return fn();
  } catch (const InputError& e) {
    return Error{e.what()};
  }
}

}  // namespace si
