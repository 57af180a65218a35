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

// The names of a table's rows (each with a `name`) that keep(row) accepts, in order.
template <class Row, class Keep>
NameList row_names(const std::vector<Row>& rows, Keep keep) {
  NameList n;
  for (const Row& r : rows)
    if (keep(r)) n.push_back(r.name);
  return n;
}
template <class Row>
NameList row_names(const std::vector<Row>& rows) {
  return row_names(rows, [](const Row&) { return true; });
}
// The row of that name, or nullptr.
template <class Row>
const Row* find_row(const std::vector<Row>& rows, const std::string& name) {
  for (const Row& r : rows)
    if (name == r.name) return &r;
  return nullptr;
}

}  // namespace plb
