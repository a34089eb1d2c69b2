// What the viewer's mode keys switch, as one table: each entry names its key, the mode it
// switches and how. A new mode value (a compositing operator, a backend) is one more value in
// its entry's list; a new mode is one more entry.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/headless.h"
#include <psplat/settings.h>

namespace psplat {

// Everything the mode keys can change: what is drawn and into which target format.
struct ViewModes {
  RenderSettings settings;
  TargetFormat format = TargetFormat::Rgba8;
};

struct ModeKey {
  char key;            // the key, as the keyboard and --script name it: '1', 'k'
  std::string mode;    // "aa", "kernel", ... as the window title and docs name it
  std::string values;  // "none, swan, ewa, mip": what the key steps through, for the help
  std::function<void(ViewModes&)> next;              // step to the next value, wrapping round
  std::function<std::string(const ViewModes&)> value;  // the current value's name
  std::function<std::string(const ViewModes&)> flag;   // psplat render's option for it: "--aa swan", "" for none
};

const std::vector<ModeKey>& modeKeys();

// "aa swan, kernel gaussian, ..., k line off": every mode in the table's order.
std::string describeModes(const ViewModes& modes);

// The psplat render options that draw the same image ("--aa swan --kernel gaussian ...
// --format rgba8 [--show-k]"), for reproducing a screenshot.
std::string renderFlags(const ViewModes& modes);

}  // namespace psplat
