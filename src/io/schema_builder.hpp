// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
/// @file
/// Building the JSON Schemas of the config files (private to src/io; public entry:
/// tiltrotor/io/schema.hpp). Each loader file describes its mappings with these helpers next to its
/// key tables and from the same tables, so a schema cannot list a key the loader refuses or miss one
/// it reads. The schemas check structure (which keys a mapping may have, which names a choice takes,
/// what is a list or a mapping); ranges, units and cross-checks are the loader's (its messages name
/// file, line and key).
#include <nlohmann/json.hpp>

#include "tiltrotor/model/params.hpp"

#include <span>
#include <string_view>
#include <utility>
#include <vector>

namespace tiltrotor::schema {

using Json = nlohmann::json;
/// A child of a mapping: its key and the schema of its value.
using Child = std::pair<std::string_view, Json>;

/// Any value (left to the loader).
Json Any();
/// A number; a string; true or false.
Json Number();
Json String();
Json Bool();
/// One of `names`.
Json Enum(std::span<const std::string_view> names);
/// A list whose elements each match `item` (and has at least `min_items`).
Json ListOf(Json item, std::size_t min_items = 0);
/// A list of exactly `n` numbers.
Json Numbers(std::size_t n);
/// Either of the schemas.
Json AnyOf(std::vector<Json> alternatives);
/// A reference to a definition of the document's `$defs` ("#/$defs/NAME").
Json Ref(std::string_view name);

/// A mapping whose keys are exactly `keys` (an unknown key fails), with the schemas `children` for
/// some of them (the others: Any()), `required` of them required. A child or required key that is not
/// in `keys` is a programming error (std::logic_error).
Json Mapping(std::span<const std::string_view> keys, std::vector<Child> children = {},
             std::span<const std::string_view> required = {});

/// A mapping chosen by its `type:` key: `type` must be one of `types`, and the mapping is then
/// variants[i] (a Mapping() whose keys include "type").
Json ByType(std::span<const std::string_view> types, std::vector<Json> variants);

/// A mapping with any keys matching `key` (Enum or String()) whose values each match `value`.
Json MapOf(Json key, Json value);

// ---- the fragments, each next to its loader ----------------------------------------------------------

/// A vehicle mapping (src/io/config.cpp).
Json VehicleSchema();
/// A scenario file's root (src/io/config.cpp), with its own `$defs` ("channel"); its `vehicle:` and
/// controller refer to the `$defs` "vehicle" and "controller" the document adds.
Json ScenarioSchema();
/// A controller mapping (src/io/control_config.cpp): its `options:` list what each type reads (with
/// the default) when designed for each of `vehicles` it can fly. And a scenario's `control:` section.
Json ControllerSchema(std::span<const ControllerTypeOptions> controllers);
Json ControlSchema();
/// A `reference:` mapping (src/io/reference_config.cpp) and its `type: mission` variant
/// (src/io/mission_config.cpp).
Json ReferenceSchema();
Json MissionSchema();
/// A campaign file's root (src/io/campaign_config.cpp).
/// `controllers`: every controller type's options, whose numeric ones are the campaign's
/// control.controller.options.KEY parameter paths.
Json CampaignSchema(std::span<const ControllerTypeOptions> controllers);

}  // namespace tiltrotor::schema
