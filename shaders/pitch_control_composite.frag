#version 330 core
// The dominance / pitch-control colours over the grass at screen resolution, opaque, with the
// boundary (margin 0, i.e. P = 0.5) as a line about 1.5 pixels wide: where the value is within
// its screen-space rate of change of the level. Texture coordinates from pitch_quad.vert.
uniform sampler2D u_colours;  // RGBA8, alpha = how much of the colour covers the grass
uniform sampler2D u_values;   // R32F: the margin, or P
uniform vec3 u_grass;
uniform float u_level;        // the boundary: 0 (margin) or 0.5 (P)
in vec2 v_uv;
out vec4 o_colour;
void main() {
  vec4 c = texture(u_colours, v_uv);
  float v = texture(u_values, v_uv).r - u_level;
  float w = max(fwidth(v), 1e-6);
  float line = 1.0 - smoothstep(0.75, 1.5, abs(v) / w);
  o_colour = vec4(mix(mix(u_grass, c.rgb, c.a), vec3(0.08), line), 1.0);
}
