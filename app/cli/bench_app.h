#pragma once
// `fieldlens bench` cases of the app: headless frames of the sample at 1280x800.
namespace fieldlens::cli::bench_app {

double frame();                   // full UI, no overlays, stepping one show a frame; median of 200
double frame_static();            // the same, the same show every frame
double frame_heatmap();           // heatmap overlay, stepping one show a frame (recomputed every frame)
// Pitch control for the 22 players while playing (one show a frame, the 0.4 m grid), as the
// window draws it (no static field cache); the same frame without it; and the paused 0.2 m grid
// recomputed every frame (stepping).
double frame_pitch_control();
double frame_playing_no_overlay();
double frame_pitch_control_fine();
double frame_overlays_playing();  // every overlay on, playing at 16x (the world changes every frame)
double frame_overlays_static();   // every overlay on, the same show every frame
// The window's frames playing the sample at 1x: partial redraw, decision strip, one show a frame.
double frame_playing_partial();
// The same with the first-run defaults' overlays (heatmap, arcs, decisions; the ball holder's S).
double frame_playing_defaults();
// The decision strip's series of a whole log, from start to the last show (median of 5):
// the sample, or $FIELDLENS_BENCH_LOG.
double decision_series();

}  // namespace fieldlens::cli::bench_app
