// The viewer's --script: a scripted input sequence, one command a line, that stands in for the
// keyboard and mouse (tests, and reproducible demonstrations). docs/viewer.md lists the
// commands; a '#' starts a comment.
//   frames N          draw N frames
//   key K             press and release key K (a letter, a digit, or escape)
//   hold K N          hold movement key K (w a s d q e) down for N frames, drawing them
//   look DX DY        drag the mouse by DX, DY pixels (right and down positive)
//   wheel N           turn the wheel N steps (negative: slower)
//   size WxH          resize the window and the image
//   screenshot PATH   write the last frame drawn (.png or .exr), as psplat render -o would
#pragma once

#include <string>
#include <vector>

#include <psplat/scene.h>

namespace psplat {

struct ScriptStep {
  enum class Kind { Frames, Key, Hold, Look, Wheel, Size, Screenshot };
  Kind kind = Kind::Frames;
  int line = 0;           // in the script file, for messages
  int count = 0;          // frames (Frames, Hold), steps (Wheel)
  char key = 0;           // Key, Hold: lower-case letter or digit; 27 for escape
  double dx = 0, dy = 0;  // Look
  ImageSize size;         // Size
  std::string path;       // Screenshot
};

// Parse a script's text; `origin` names it in messages. Throws Error "FILE line N: ...".
std::vector<ScriptStep> parseScript(const std::string& text, const std::string& origin);
std::vector<ScriptStep> readScript(const std::string& path);

// The movement keys and what each does, for hold and the help.
bool isMovementKey(char key);

}  // namespace psplat
