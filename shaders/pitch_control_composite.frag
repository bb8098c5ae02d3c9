#version 330 core
// Dominance / pitch control over the grass at screen resolution, opaque. llvmpipe pays for every
// operation at every pixel of the pitch, so the colours come ready from the field-resolution pass
// (pitch_control.frag) in one RGBA8 read, as the heatmap's do; its alpha holds the value around
// the boundary (0.5 there), from which the boundary is drawn as a line about 1.5 pixels wide:
// where alpha is within its screen-space rate of change of 0.5. Coordinates from pitch_quad.vert.
uniform sampler2D u_colours;
in vec2 v_uv;
out vec4 o_colour;

void main() {
  vec4 c = texture(u_colours, v_uv);
  float x = c.a - 0.5;
  float line = clamp(1.5 - abs(x) / max(fwidth(x), 1e-6), 0.0, 1.0);
  o_colour = vec4(mix(c.rgb, vec3(0.08), line), 1.0);
}
