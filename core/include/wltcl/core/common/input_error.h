#pragma once

#include <stdexcept>
#include <string>

namespace wltcl::core {

// Bad input from a user or a file: the message says which file or field and what was expected,
// so that it can be shown to the user as it is.
class InputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

}  // namespace wltcl::core
