#include "result_reader.h"

#include <nlohmann/json.hpp>
#include <optional>

namespace si::cli {
namespace {

using Json = nlohmann::json;

// The keys of one JSON object, read with their types checked; the first problem is kept and named by
// `where` and the key.
class ObjectReader {
 public:
  ObjectReader(const Json& object, std::string where) : object_(object), where_(std::move(where)) {}

  double Number(const char* key) { return Get(key, "a number", &Json::is_number, 0.0); }
  std::string Text(const char* key) { return Get(key, "a string", &Json::is_string, std::string()); }
  bool Flag(const char* key) { return Get(key, "true or false", &Json::is_boolean, false); }
  std::uint64_t Count(const char* key) {
    return Get(key, "a non-negative integer", &Json::is_number_unsigned, std::uint64_t{0});
  }
  const Json& Array(const char* key) {
    static const Json kEmpty = Json::array();
    if (!Check(key, "an array", &Json::is_array)) return kEmpty;
    return object_.at(key);
  }
  // Keeps `inner` (a nested object's or an element's problem) unless a problem is kept already.
  void Absorb(const std::optional<Error>& inner) {
    if (!error_ && inner) error_ = inner;
  }
  [[nodiscard]] const std::optional<Error>& error() const { return error_; }
  [[nodiscard]] const std::string& where() const { return where_; }

 private:
  bool Check(const char* key, const char* type, bool (Json::*is)() const noexcept) {
    if (error_) return false;
    if (!object_.is_object() || !object_.contains(key) || !(object_.at(key).*is)()) {
      error_ = Error{where_ + ": key '" + key + "': expected " + type};
      return false;
    }
    return true;
  }
  template <class T>
  T Get(const char* key, const char* type, bool (Json::*is)() const noexcept, T fallback) {
    return Check(key, type, is) ? object_.at(key).get<T>() : fallback;
  }

  const Json& object_;
  std::string where_;
  std::optional<Error> error_;
};

sim::VehicleResult ReadVehicle(ObjectReader& in) {
  sim::VehicleResult v;
  v.name = in.Text("name");
  v.role = in.Text("role");
  v.alive = in.Flag("alive");
  v.distance_m = in.Number("distance_m");
  v.comm_bytes_sent = static_cast<std::size_t>(in.Count("comm_bytes_sent"));
  v.messages_sent = static_cast<std::size_t>(in.Count("messages_sent"));
  v.best_record_sum = in.Number("best_record_sum");
  v.killed_by_fault = in.Flag("killed_by_fault");
  for (const Json& box : in.Array("boxes_entered")) {
    if (!box.is_number_integer()) {
      in.Absorb(Error{in.where() + ": key 'boxes_entered': expected integers"});
      break;
    }
    v.boxes_entered.push_back(box.get<int>());
  }
  return v;
}

void ReadTimeline(ObjectReader& in, sim::MissionResult& r) {
  for (const Json& sample : in.Array("timeline")) {
    if (!sample.is_array() || sample.size() != 2 || !sample[0].is_number() || !sample[1].is_number()) {
      in.Absorb(Error{in.where() + ": key 'timeline': expected [time_s, score] pairs"});
      return;
    }
    r.timeline.emplace_back(sample[0].get<double>(), sample[1].get<double>());
  }
}

}  // namespace

Expected<sim::MissionResult> ParseResultJson(const std::string& text, const std::string& source) {
  const Json json = Json::parse(text, nullptr, false);
  if (json.is_discarded()) return Error{source + ": not valid JSON"};
  ObjectReader in(json, source);
  sim::MissionResult r;
  r.scenario = in.Text("scenario");
  r.strategy = in.Text("strategy");
  r.fleet = in.Text("fleet");
  r.seed = in.Count("seed");
  r.comm_mode = in.Text("comm_mode");
  r.time_limit_s = in.Number("time_limit_s");
  r.score = in.Number("score");
  r.max_score = in.Number("max_score");
  r.points_detected = static_cast<std::size_t>(in.Count("points_detected"));
  std::size_t i = 0;
  for (const Json& vehicle : in.Array("vehicles")) {
    ObjectReader v(vehicle, source + ": vehicles[" + std::to_string(i++) + "]");
    r.vehicles.push_back(ReadVehicle(v));
    in.Absorb(v.error());
  }
  ReadTimeline(in, r);
  if (in.error()) return *in.error();
  return r;
}

}  // namespace si::cli
