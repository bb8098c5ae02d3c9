#pragma once
// The decision model of Wang, Chen, Zhao & Ju (2004) as fieldlens computes it
// (/work/shared/docs/model-spec.md is authoritative). Include this for all of it, or the
// one header you need:
//
//   model_params.h     ModelParams: every tunable (shoot_threshold, d_unit, xi rules, ...)
//   visual_angle.h     alpha, formula (2), stable atan2 form; d along x in d_unit
//   evaluation.h       Shooting_Success (Model 1, (1)), Defensive (Model 2, (3)), the paper's
//                      gradient (4), the field-space gradient, Believe (Model 3, (5))
//   interference.h     xi: opponents in the shot triangle + others within press_radius
//   kick_ability.h     f / f_max from the heterogeneous player types
//   iso_angle_arc.h    circles of equal visual angle through both posts
//   shot_evaluation.h  S at one point with every input (ShotEvaluation)
//   possession.h       possession per play mode, the ball holder, can-kick
//   formation.h        zone grids, home positions, 8-connected areas; parse_formation
//   offense.h          the holder's chain: shoot / pass / dribble / hold, with candidates
//   defense.h          the other side's chain: trace / gradient / home
//   world_decisions.h  decide_all: possession, holder and one decision per player
//   decision_text.h    explain(...): one-line reasons for the inspector and the CLI
//   shooting_grid.h    S / xi / D over the pitch, vectorised, and the scalar oracle
//   calibration.h      AUC, Brier, log loss, reliability, fitted d_unit, logistic baselines
//   xg_model.h         the fitted xG model and its JSON file
//   shots.h            kicks and shots in a game's shows, their outcome and numbers (issue 16)
#include "model/decision_text.h"
#include "model/defense.h"
#include "model/evaluation.h"
#include "model/formation.h"
#include "model/interference.h"
#include "model/iso_angle_arc.h"
#include "model/kick_ability.h"
#include "model/model_params.h"
#include "model/offense.h"
#include "model/possession.h"
#include "model/shooting_grid.h"
#include "model/shot_evaluation.h"
#include "model/shots.h"
#include "model/calibration.h"
#include "model/xg_model.h"
#include "model/visual_angle.h"
#include "model/world_decisions.h"
