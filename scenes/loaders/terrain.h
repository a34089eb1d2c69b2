// The paper's Fig. 8: a height field becomes columns of splats, one per grid point at its
// height, plus the extra splats that fill the holes where a column stands above a neighbour
// (stacked down to the lowest neighbour, one vertical step apart). Coloured by an image of the
// same grid or by an elevation colour map, then diffusely shaded from the surface normal.
#pragma once

#include <string>

#include "scenes/json_fields.h"
#include "scenes/loaders/classification.h"
#include "scenes/loaders/volume.h"
#include <psplat/scene.h>

namespace psplat {

struct TerrainParams {
  std::string colorFile;          // a 3-component NRRD of the same grid; empty: the colour map
  bool spacingGiven = false;      // `spacing` replaces the height field's own
  glm::dvec2 spacing{1.0};        // x (along the rows) and z (between rows), world units
  double heightScale = 1.0;       // vertical exaggeration of the heights
  bool fillHoles = true;          // add the hole-filling splats
  Ramp<glm::vec3> colorMap;       // over elevation normalised to [0, 1]; empty: the default map
  Shading shading;
};

// A scene file's "terrain" object.
TerrainParams parseTerrainParams(const JsonFields& fields);

// Heights: a 2D scalar raster (x along axis 0, rows along axis 1). Colours: null, or a raster of
// 3 components of the same size, in [0, 1] (or [0, 255] for integer data, detected by range).
// World axes: x east along the rows, y up (height), z along the columns.
void buildTerrain(const Volume& heights, const Volume* colors, const TerrainParams& params, Scene& scene);

// Low over the near edge, looking toward the far one and the horizon, as the paper's Fig. 8.
void flyOverCamera(const Volume& heights, const TerrainParams& params, Scene& scene);

}  // namespace psplat
