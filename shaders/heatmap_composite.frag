#version 330 core
// The heatmap's colour texture laid over the grass at screen resolution, opaque: the picture
// the field shows under the pitch lines. Made only when the heatmap or the camera changes;
// every frame then copies it in place of the grass clear (no blending, no resampling).
uniform sampler2D u_colours;  // RGBA8, alpha = the heatmap's opacity
uniform vec2 u_origin;        // screen pixel (top-left origin) of this target's top-left corner
uniform float u_height;       // this target's height in pixels
uniform vec2 u_pitch_min;     // the whole pitch on screen: top-left corner and size in pixels
uniform vec2 u_pitch_size;
uniform int u_swapped;        // the camera turns the picture round
uniform vec3 u_grass;
out vec4 o_colour;

void main() {
  // GL rows count from the bottom; the target's row 0 is the pitch rectangle's bottom edge.
  vec2 screen = vec2(u_origin.x + gl_FragCoord.x, u_origin.y + u_height - gl_FragCoord.y);
  vec2 uv = (screen - u_pitch_min) / u_pitch_size;
  if (u_swapped != 0) uv = vec2(1.0) - uv;
  vec4 c = texture(u_colours, uv);
  o_colour = vec4(mix(u_grass, c.rgb, c.a), 1.0);
}
