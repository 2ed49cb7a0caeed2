#pragma once
// render still names the session's types from gyropanel::app (it moves to a namespace of its
// own separately): every session header brings them there until it does.

namespace gyropanel::session {}

namespace gyropanel::app {
using namespace gyropanel::session;
}  // namespace gyropanel::app
