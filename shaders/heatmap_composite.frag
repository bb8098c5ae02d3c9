#version 330 core
// The heatmap's colour texture over the grass at screen resolution, opaque: the picture the
// field shows under the pitch lines (HeatmapRenderer::compose and compose_under). llvmpipe pays
// per fragment and this covers the pitch, so nothing here but the sample and the grass mix:
// the texture coordinates come interpolated from the viewport's corners (pitch_quad.vert).
uniform sampler2D u_colours;  // RGBA8, alpha = the heatmap's opacity
uniform vec3 u_grass;
in vec2 v_uv;
out vec4 o_colour;
void main() {
  vec4 c = texture(u_colours, v_uv);
  o_colour = vec4(mix(u_grass, c.rgb, c.a), 1.0);
}
