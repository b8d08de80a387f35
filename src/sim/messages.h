#pragma once
// Messages between nodes are typed values, never strings, and the simulator does not know their types:
// it moves opaque payloads, and knows of each only its type name and its encoded size in bytes (what it
// counts as communication cost). A strategy defines its message types in its own folder; a message type
// is any copyable struct with
//   static constexpr const char* kTypeName = "strategy.what";  // unique among all message types
//   [[nodiscard]] std::size_t EncodedSizeBytes() const;         // its fields on the wire
// and a receiver reads a payload with `message.payload.As<T>()` (null when it is another type).

#include <cstddef>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

namespace si::sim {

class Payload {
 public:
  Payload() = default;

  // Wraps a message value. Implicit, so that `Message{"", to, MyMessage{...}}` reads naturally.
  template <class T, class = std::enable_if_t<!std::is_same_v<std::decay_t<T>, Payload>>>
  Payload(T&& value)  // NOLINT(google-explicit-constructor, bugprone-forwarding-reference-overload)
      : type_(&TypeOf<std::decay_t<T>>()),
        size_bytes_(value.EncodedSizeBytes()),
        data_(std::make_shared<const std::decay_t<T>>(std::forward<T>(value))) {}

  // The value if it is a T, else null. The value is immutable and shared by every copy of the message
  // (a broadcast is delivered to each recipient without copying it).
  template <class T>
  [[nodiscard]] const T* As() const {
    return type_ == &TypeOf<T>() ? static_cast<const T*>(data_.get()) : nullptr;
  }
  template <class T>
  [[nodiscard]] bool Is() const {
    return type_ == &TypeOf<T>();
  }

  [[nodiscard]] bool empty() const { return data_ == nullptr; }
  [[nodiscard]] const char* type_name() const { return type_ != nullptr ? type_->name : ""; }
  [[nodiscard]] std::size_t size_bytes() const { return size_bytes_; }

 private:
  struct TypeInfo {
    const char* name;
  };
  // One object per message type in the whole program: its address is the type's identity.
  template <class T>
  static const TypeInfo& TypeOf() {
    static const TypeInfo info{T::kTypeName};
    return info;
  }

  const TypeInfo* type_ = nullptr;
  std::size_t size_bytes_ = 0;
  std::shared_ptr<const void> data_;
};

constexpr const char* kBroadcast = "";  // `to` of a message for every node in direct line of sight

struct Message {
  std::string from;
  std::string to;  // a node name, or kBroadcast
  Payload payload;
};

// Bytes of the message on a wire: header (sender and recipient names with their lengths, a type tag)
// plus the payload's own encoded size.
std::size_t EncodedSize(const Message& message);

}  // namespace si::sim
