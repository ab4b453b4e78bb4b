// record's one field-table mechanism, for its YAML and its JSON alike: a map of a file (a YAML
// map of a scenario or of a task, yaml_fields.h; a JSON object of summary.json,
// record/src/summary.cpp) is a table of fields, each listed once with its key, how it is read
// and how it is written, and the rules between them. A format supplies the types its
// functions see (a Format with Reader: what reads and refuses, with the messages; Value: a
// field's value where it is in the file; Map: the map being read, for a missing field's
// default; Text: a written value) and its own reader and writer of a table, which keep the
// format's order of reading and its messages (yaml_fields.h: read_map; summary.cpp: the JSON
// object's).
#pragma once

#include <span>
#include <string_view>

namespace fingergait::record {

// One field of a map: its key, how it is read into an Into and how it is written from a
// From. Most maps read into the struct they write from; some read into one that also holds
// what reading needs (the finger count, the hand's defaults) or what it reports (where a
// contact's u was given).
template <class Format, class Into, class From = Into>
struct FieldOf {
  std::string_view key;
  // The value given in the file, into `into`, refused through the reader. nullptr: a key
  // the map accepts whose value a rule of the table refuses.
  void (*read)(const typename Format::Reader& reader, const typename Format::Value& value,
               Into& into) = nullptr;
  // The value of `from` as the format's text (YAML: a scalar or a flow collection, or with
  // `block` the lines of a block map or list, unindented). nullptr: never written.
  typename Format::Text (*write)(const From& from) = nullptr;
  bool required = false;  // refused when missing
  // When the key is missing and not required: what follows from the fields read before it
  // (nullptr: the member initialisers' defaults stand).
  void (*absent)(const typename Format::Reader& reader, const typename Format::Map& map,
                 Into& into) = nullptr;
  // Whether the writer writes the field for `from` (nullptr: always).
  bool (*written)(const From& from) = nullptr;
  bool block = false;       // YAML: written on the lines under its key, indented by two
  bool write_last = false;  // written after the map's other fields
};

// A rule about several fields of a map, run when reading reaches the field `before`,
// before that field is read (empty: after the last field).
template <class Format, class Into>
struct MapRuleOf {
  std::string_view before;
  void (*check)(const typename Format::Reader& reader, const typename Format::Map& map,
                Into& into) = nullptr;
};

// A map's table: its fields in the order they are read in and written in (write_last fields
// after the others), and its rules.
template <class Format, class Into, class From = Into>
struct MapSpecOf {
  std::span<const FieldOf<Format, Into, From>> fields;
  std::span<const MapRuleOf<Format, Into>> rules = {};
};

}  // namespace fingergait::record
