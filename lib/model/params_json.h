// Parameters from JSON: each member of an object set by name through the parameter table.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "core/json_util.h"
#include "model/params.h"

namespace plb {

// Sets each member of an object as a parameter of the set (numbers, strings, arrays of numbers);
// errors name the member.
void json_params(ParamSet& set, const nlohmann::json& j, const std::string& where);

}  // namespace plb
