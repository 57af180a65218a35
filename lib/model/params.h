// Parameters by name: one table (name, type, range, default, meaning) drives the setters'
// validation, the getters and docs/parameters.md (`plumbago params`).
#pragma once
#include <map>
#include <string>
#include <vector>

namespace plb {

enum class ParamType { Int, Float, String, Floats };

struct ParamSpec {
  const char* object;      // "pencil" or "paper"
  const char* name;
  ParamType type;
  double min, def, max;    // numbers (for Floats: the range of each element)
  const char* def_string;  // String default
  const char* choices;     // String: '|'-separated allowed values, nullptr = any
  int min_count, max_count;  // Floats: allowed number of elements (0 = may be empty)
  const char* doc;
};

// Returns every parameter of every object, in documentation order.
const std::vector<ParamSpec>& param_table();
// Returns the spec of object.name, or nullptr.
const ParamSpec* find_param(const std::string& object, const std::string& name);
// Returns the parameter table as a Markdown document.
std::string params_markdown();

// The values of one object's parameters, validated against the table on every set.
class ParamSet {
 public:
  explicit ParamSet(const char* object);
  // Each setter throws PLB_ERROR_UNKNOWN_PARAMETER, PLB_ERROR_WRONG_TYPE or
  // PLB_ERROR_OUT_OF_RANGE (NaN and infinities included) and then leaves the set unchanged.
  void set_int(const std::string& name, long long value);
  void set_float(const std::string& name, double value);
  void set_string(const std::string& name, const std::string& value);
  void set_floats(const std::string& name, const std::vector<float>& values);
  long long get_int(const std::string& name) const;
  double get_float(const std::string& name) const;
  // Returns Int and Float parameters as double (used by the C getters).
  double get_number(const std::string& name) const;
  const std::string& get_string(const std::string& name) const;
  const std::vector<float>& get_floats(const std::string& name) const;
  // Returns whether the parameter was set explicitly (some defaults depend on others).
  bool is_set(const std::string& name) const;

 private:
  struct Value {
    double number = 0;
    std::string text;
    std::vector<float> list;
    bool set = false;
  };
  const ParamSpec& spec(const std::string& name, ParamType want) const;
  std::string object_;
  std::map<std::string, Value> values_;
};

// An accuracy mode (docs/accuracy.md): "exact"; "sparse:K", every K-th dab of a pencil stroke,
// each laying the bite, damage and saturation of the K it stands for (lib/device/paper.cpp).
struct AccuracyMode {
  int sparse = 1;  // sparse:K (1: exact)
};
// Parses a mode; throws PLB_ERROR_OUT_OF_RANGE for anything else (the paper's setter does).
AccuracyMode accuracy_mode(const std::string& mode);

}  // namespace plb
