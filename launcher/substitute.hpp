// ${name} expansion in launch-file strings. Unknown names are errors, not
// empty strings, so a typo cannot silently turn into a wrong path.
#pragma once

#include "launcher/yaml_fields.hpp"

#include <map>
#include <string>

namespace launcher {

using Variables = std::map<std::string, std::string>;

// Expands every ${name} in `text`; "$$" stands for a literal "$". Throws
// LaunchError naming `source` and the text's key on an unknown or unclosed one.
std::string substitute(const Text& text, const Variables& vars, const std::string& source);

}  // namespace launcher
