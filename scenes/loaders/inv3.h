// InVesalius 3 projects (.inv3, format 1 and later: what InVesalius 3.0 to 3.1 save, and Debian's
// invesalius-examples ship): a tar archive, gzip'd or plain, holding main.plist (an XML property
// list) and the image it names, matrix.dat: the raw samples of a numpy array of shape
// [slices, rows, columns] in C order, little-endian. Masks, surfaces and measurements in the
// project are not read.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "scenes/loaders/volume.h"

namespace psplat {

// Parse a project held in memory; `origin` names it in messages. The volume has i along the
// columns, j along the rows and k along the slices, with main.plist's `spacing` (x, y, z) and
// no patient orientation: the same volume a NRRD of matrix.dat with those spacings gives.
Volume parseInv3(const std::uint8_t* data, std::size_t size, const std::string& origin);

Volume loadInv3(const std::string& path);

}  // namespace psplat
