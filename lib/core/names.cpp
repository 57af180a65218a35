#include "core/names.h"

namespace plb {

std::string name_list(const NameList& names) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i)
    s += std::string(i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return s;
}

std::string name_choices(const NameList& names, const char* separator) {
  std::string s;
  for (size_t i = 0; i < names.size(); ++i) s += std::string(i == 0 ? "" : separator) + names[i];
  return s;
}

int name_index(const NameList& names, const std::string& name) {
  for (size_t i = 0; i < names.size(); ++i)
    if (name == names[i]) return int(i);
  return -1;
}

}  // namespace plb
