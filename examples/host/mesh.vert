#version 450
// The host's opaque mesh: world positions through its own view-projection matrix.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 color;
layout(push_constant) uniform Push { mat4 viewProjection; };
layout(location = 0) out vec3 outColor;
void main() {
  gl_Position = viewProjection * vec4(position, 1.0);
  outColor = color;
}
