#version 330 core
// The heatmap's colour texture (already over the grass: heatmap_colour.frag) at screen
// resolution, opaque: the picture the field shows under the pitch lines (HeatmapRenderer::
// compose, compose_under and draw_direct). llvmpipe pays per fragment and this covers the
// pitch, so nothing here but the sample: a shader that only samples one texture and writes it
// unblended is one llvmpipe can draw on its fast linear path. The texture coordinates come
// interpolated from the viewport's corners (pitch_quad.vert).
uniform sampler2D u_colours;
in vec2 v_uv;
out vec4 o_colour;
void main() { o_colour = texture(u_colours, v_uv); }
