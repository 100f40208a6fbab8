#pragma once
// The IDL of Taut's types as self-contained OMG IDL text (the schema encoding "omgidl" of
// MCAP and Foxglove): the type's file with common.idl in place of its #include. The text is
// the idl/ files' own, embedded at build time. Pure.

#include <string>
#include <string_view>

namespace taut::recording {

// The omgidl schema of a registered type name, e.g. "taut::msg::VehicleState"; throws
// std::invalid_argument naming the type when no idl/ file defines it.
std::string omgidl_schema(std::string_view type_name);

}  // namespace taut::recording
