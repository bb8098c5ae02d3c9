#version 330 core
// The heatmap over the grass while playing (HeatmapRenderer::compose_under), drawn straight
// into the frame over the pitch rectangle and blended under what the static field cache put
// there. llvmpipe pays per fragment, so nothing here but the sample and the grass mix.
uniform sampler2D u_colours;  // RGBA8, alpha = the heatmap's opacity
uniform vec3 u_grass;
in vec2 v_uv;
out vec4 o_colour;
void main() {
  vec4 c = texture(u_colours, v_uv);
  o_colour = vec4(mix(u_grass, c.rgb, c.a), 1.0);
}
