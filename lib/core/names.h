// Sets of names as the tables that own them list them (paper textures, tools, mark kinds,
// methods, ...): the lists every reader, message, choice and the C API's plbGetName take from.
#pragma once
#include <string>
#include <vector>

namespace plb {

using NameList = std::vector<const char*>;

// "a, b or c"
std::string name_list(const NameList& names);
// "a|b|c" (or the names joined by another separator)
std::string name_choices(const NameList& names, const char* separator = "|");
// The index of `name`, or -1.
int name_index(const NameList& names, const std::string& name);

}  // namespace plb
