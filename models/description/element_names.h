#pragma once
// The names a robot description gives MJCF and URDF elements (its robot,
// bodies, joints, actuators and sites): written unescaped into both XML
// formats and into file names, so they are kept to what every reader of
// those formats takes.

#include <string>

namespace testbed::models {

/// Printable ASCII without spaces, quotes, '<', '>' or '&'; not empty.
bool IsElementName(const std::string& name);

/// What IsElementName accepts, for messages: "expected a name of …".
extern const char* const kElementNameRule;

/// `name` for a message: quoted, with bytes outside printable ASCII as \xNN.
std::string QuotedName(const std::string& name);

}  // namespace testbed::models
