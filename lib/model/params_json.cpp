#include "model/params_json.h"

#include "core/errors.h"

namespace plb {

void json_params(ParamSet& set, const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) json_bad(where, "expected an object of parameters");
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string w = where + "." + it.key();
    try {
      if (it->is_string()) set.set_string(it.key(), it->get<std::string>());
      else if (it->is_number_integer()) {
        // an integer may be given to a float parameter
        try {
          set.set_int(it.key(), it->get<long long>());
        } catch (const Error& e) {
          if (e.code() != PLB_ERROR_WRONG_TYPE) throw;
          set.set_float(it.key(), it->get<double>());
        }
      } else if (it->is_number()) set.set_float(it.key(), it->get<double>());
      else if (it->is_array()) {
        std::vector<float> v;
        for (const auto& x : *it) {
          if (!x.is_number()) json_bad(w, "expected an array of numbers");
          v.push_back(x.get<float>());
        }
        set.set_floats(it.key(), v);
      } else json_bad(w, "expected a number, a string or an array of numbers");
    } catch (const Error& e) {
      if (e.code() == PLB_ERROR_INVALID_ARGUMENT && std::string(e.what()).rfind(w, 0) == 0) throw;
      fail(e.code(), w + ": " + e.what());
    }
  }
}

}  // namespace plb
