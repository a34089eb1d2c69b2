#version 450
// The expected depth as the host's depth-buffer value (engine/layer_depth.h): one full-target
// triangle (fill.vert) writes gl_FragDepth at every pixel from the frame's layers, read from
// the buffer its backend keeps them in.
layout(std430, set = 0, binding = 0) readonly buffer Layers { uint words[]; };
layout(push_constant) uniform Push {
  vec4 depth;   // x, y: the host's z = x + y / Z (w = 1, orthographic: x + y Z); z: the far plane's
                // value, where nothing is drawn
  uvec4 shape;  // x: width; y: 0 the raster backend's (RGBA32F sums, then RGBA32UI states from
                // word z), 1 the compute backend's (PSPLAT_LAYER_WORDS words a pixel, Z first)
} push;

void main() {
  const uint p = uint(gl_FragCoord.y) * push.shape.x + uint(gl_FragCoord.x);
  float z;
  if (push.shape.y == 0u) {
    const float alpha = uintBitsToFloat(words[push.shape.z + 4u * p]);
    z = alpha > 0.0 ? uintBitsToFloat(words[4u * p]) / alpha : 0.0;  // as readLayers divides
  } else {
    z = uintBitsToFloat(words[8u * p]);
  }
  gl_FragDepth = !(z > 0.0)          ? push.depth.z
                 : push.depth.w != 0.0 ? push.depth.x + push.depth.y * z
                                       : push.depth.x + push.depth.y / z;
}
