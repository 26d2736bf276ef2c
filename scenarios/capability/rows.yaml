# The capability table's rows (docs/CAPABILITIES.md, issue 28): each row's
# recorded figure and the check that it holds there. PROVISIONAL figures
# (measured before the walk plans within its drives): re-measuring a row is
# its `measure` command, then one edit of its `figure`.
#
#   scripts/capability.py check scenarios/capability/rows.yaml --out DIR [--long] [--only NAME]
#
# ctest `capability_rows` runs every row with a `short` entry, shortened so;
# `capability_rows_long` (disabled: `ctest -R capability_rows_long -C long`
# does not run it, see docs/CAPABILITIES.md) runs every row at full length.
#
# Keys of a row:
#   name     a short id (letters, digits, _)
#   row      the table's row
#   kind     the check, scripts/capability.py's criterion of the measurement:
#            walk     sustained (judge_walk: no fall, >= 90 % of the planned
#                     distance, the ZMP criterion, no winding at its maximum)
#            thermal  a walk of `minutes`: no fall, no winding at its
#                     maximum, >= 90 % of the planned distance
#            push     recovered: no fall, one run per direction
#            stairs, slope  no fall, no winding at its maximum, the height
#                     changed by the plan within 3 cm (judge_terrain)
#            turn     no fall, the ZMP criterion, no winding at its maximum,
#                     the soles turned >= 95 % of the plan
#   base     the scenario varied (a name in scenarios/ or a path from the repo)
#   set      {path: value} applied to every run (a sweep's `set`)
#   figure   the recorded figure, the check's inputs:
#            walk, thermal: step_length [m], time_scale (x the base's single
#            and double support times); walk: steps; thermal: minutes
#            push: impulse {+x: N s, -x, +y, -y}; start [s], optional: the
#            push's start (one, or {+x: s, ...} one for each direction;
#            absent: the base's), e.g. a phase of a walk
#            stairs: rise [m]; slope: angle_deg; both: time_scale
#            turn: turn_deg (a step), time_scale
#   expect   ok (default) or fails (a row whose figure is "none": the check
#            holds while its easiest case still fails)
#   short    for ctest: the figure's keys replaced (steps, minutes; push:
#            impulse, some of the figure's directions at its values); absent:
#            the row is checked only with --long
#   measured the table's text of the figure (for the reader)
#   measure  the command that measured it
rows:
  - name: walk_static
    row: fastest sustained walk, walk_forward's gait
    kind: walk
    base: walk_forward_ideal
    set: {drives: dc_motor}
    figure: {step_length: 0.15, time_scale: 1.354256, steps: 8}
    short: {steps: 5}
    measured: 0.059 m/s cruise (0.15 m steps, 2.30 s a step)
    measure: scripts/capability.py walk --out DIR --lengths 0.05,0.1,0.15,0.2,0.25,0.3

  - name: walk_preview
    row: fastest sustained walk, walk_fast's gait
    kind: walk
    base: walk_fast_ideal
    set: {drives: dc_motor}
    figure: {step_length: 0.2, time_scale: 2.828427, steps: 8}
    short: {steps: 5}
    measured: 0.110 m/s cruise (0.2 m steps, 1.70 s a step; scenarios/walk_drives.yaml, the main job)
    measure: scripts/capability.py walk --base walk_fast_ideal --lengths 0.2 --scales 1:4 --out DIR

  - name: walk_ideal
    row: fastest sustained walk, walk_forward's gait, ideal drives
    kind: walk
    base: walk_forward_ideal
    set: {drives: ideal}
    figure: {step_length: 0.3, time_scale: 0.878126, steps: 8}
    short: {steps: 5}
    measured: 0.174 m/s cruise (0.30 m steps, 1.49 s a step)
    measure: scripts/capability.py walk --out DIR --drives ideal --lengths 0.05,0.1,0.15,0.2,0.25,0.3

  - name: thermal_preview
    row: 10-minute walk at the fastest pace, walk_fast's gait
    kind: thermal
    base: walk_fast_ideal
    set: {drives: dc_motor}
    figure: {step_length: 0.2, time_scale: 3.437239, minutes: 10}
    short: {minutes: 0.25}
    measured: 10 min walked, no fall, no winding at its maximum (waist roll 131.9 C peak, steady state 280 C, at 155 C after 14.7 min extrapolated)
    measure: scripts/capability.py thermal --base walk_fast_ideal --out DIR --length 0.2 --scale 3.437239 --minutes 10

  - name: design_0_4_walk
    row: what KUBIR needs for 0.4 m/s (the design study), sustained walk
    kind: walk
    base: scenarios/walk_0_4_design.yaml
    set: {drives: dc_motor}
    figure: {step_length: 0.25, time_scale: 1, steps: 8}
    measured: sustained, cruise 0.408 m/s, ZMP inside 0.985, no drive at its voltage line (RE 50 thighs at 48 V, 4.8:1, 6 mm and knees at 46.7 V, 3.7:1, 5.59 mm; RE 40 ankle pitch at 48 V, 3.7:1, 6 mm; RE 40 waist roll)
    measure: scripts/drive_demand.py on the gait's ideal-drive run, then build/kubir optimize scenarios/optimize/walk_0_4.yaml --out DIR --jobs 1 (docs/CAPABILITIES.md "What KUBIR needs for 0.4 m/s")

  - name: design_0_4_thermal
    row: what KUBIR needs for 0.4 m/s, 10 minutes
    kind: thermal
    base: scenarios/walk_0_4_design.yaml
    set: {drives: dc_motor}
    figure: {step_length: 0.25, time_scale: 1, minutes: 10}
    short: {minutes: 0.25}
    measured: 10 min walked (935 steps, 249.6 m, cruise 0.416 m/s), no fall, no winding at its maximum (thighs 96.1 C of 125 C, at it after 19.2 min extrapolated; ankle pitch 93.5 C of 155 C)
    measure: scripts/capability.py thermal --base scenarios/walk_0_4_design.yaml --out DIR --length 0.25 --scale 1 --minutes 10

  - name: push_standing_ankle
    row: push recovery standing, ankle only
    kind: push
    base: scenarios/push_limit/standing.yaml
    set: {drives: dc_motor}
    figure: {impulse: {+x: 41, -x: 39, +y: 51, -y: 49}}
    short: {}
    measured: 41, 39, 51, 49 N s (+x, -x, +y, -y)
    measure: scripts/push_limit.py standing --out DIR --set drives=dc_motor

  - name: push_standing_step
    row: push recovery standing, with stepping
    kind: push
    base: scenarios/push_limit/standing.yaml
    set: {drives: dc_motor, controller.params.step_adjust.enabled: true, controller.params.stand_step.enabled: true}
    figure: {impulse: {+x: 50, -x: 51, +y: 52, -y: 50}}
    short: {}
    measured: 50, 51, 52, 50 N s (+x, -x, +y, -y)
    measure: scripts/push_limit.py standing --out DIR --set drives=dc_motor --set controller.params.step_adjust.enabled=true --set controller.params.stand_step.enabled=true

  # walking: the smallest over the 10 phases of the largest impulse recovered,
  # each direction at its weakest phase (start); the short check the weakest
  # cell (+y at the double support's start); 32 s runs, a sparse log
  - name: push_walking_ankle
    row: push recovery walking (10 phases x 4 directions), ankle only
    kind: push
    base: scenarios/push_limit/walk_drives.yaml
    set: {drives: dc_motor, outputs.log_period: 0.05}
    figure:
      impulse: {+x: 31, -x: 35, +y: 11, -y: 15}
      start: {+x: 11.821747, -x: 10.464102, +y: 9.78528, -y: 12.161158}
    short: {impulse: {+y: 11}}
    measured: 31, 35, 11, 15 N s (+x, -x, +y, -y; phases 6, 2 and 7, 0, 7 of walk_drives' gait)
    measure: scripts/push_limit.py walk --base scenarios/push_limit/walk_drives.yaml --stride-start 9.78528 --stride 3.394112 --out DIR --max 63 --set outputs.log_period=0.05

  - name: push_walking_step
    row: push recovery walking (10 phases x 4 directions), with stepping
    kind: push
    base: scenarios/push_limit/walk_drives.yaml
    set: {drives: dc_motor, outputs.log_period: 0.05, controller.params.step_adjust.enabled: true}
    figure:
      impulse: {+x: 31, -x: 37, +y: 17, -y: 17}
      start: {+x: 11.821747, -x: 10.464102, +y: 9.78528, -y: 11.482336}
    short: {impulse: {+y: 17}}
    measured: 31, 37, 17, 17 N s (+x, -x, +y, -y; phases 6, 2 5 and 7, 0, 5 of walk_drives' gait)
    measure: scripts/push_limit.py walk --base scenarios/push_limit/walk_drives.yaml --stride-start 9.78528 --stride 3.394112 --out DIR --max 63 --set outputs.log_period=0.05 --set controller.params.step_adjust.enabled=true

  - name: stairs_up
    row: highest stair up
    kind: stairs
    base: stairs_up_ideal
    set: {drives: dc_motor}
    figure: {rise: 0.08125, time_scale: 2}
    measured: 0.081 m at 2 x stairs_up's step times (0.09 m fell at 50.4 s; re-measured at bd94455, study28)
    measure: scripts/capability.py stairs --way up --scale 2 --out DIR

  - name: stairs_down
    row: highest stair down
    kind: stairs
    base: stairs_down_ideal
    set: {drives: dc_motor}
    figure: {rise: 0.02, time_scale: 2}
    expect: fails
    measured: none (0.02 m fell at 2 x stairs_down's step times)
    measure: scripts/capability.py stairs --way down --scale 2 --out DIR

  - name: slope_up
    row: steepest slope up
    kind: slope
    base: slope_up_ideal
    set: {drives: dc_motor}
    figure: {angle_deg: 2.875, time_scale: 2}
    measured: 2.9 deg at 2 x slope_up's step times (3.75 deg fell at 62.7 s; re-measured at bd94455, study28)
    measure: scripts/capability.py slope --way up --scale 2 --out DIR

  - name: slope_down
    row: steepest slope down
    kind: slope
    base: slope_down_ideal
    set: {drives: dc_motor}
    figure: {angle_deg: -2, time_scale: 2}
    measured: 2 deg at 2 x slope_down's step times
    measure: scripts/capability.py slope --way down --scale 2 --out DIR

  - name: turn
    row: turn rate in place
    kind: turn
    base: turn_in_place_ideal
    set: {drives: dc_motor}
    figure: {turn_deg: 15, time_scale: 1.138789}
    measured: 5.1 deg/s cruise (15 deg a step at 1.139 x turn_in_place's times)
    measure: scripts/capability.py turn --out DIR
