# SPDX-License-Identifier: BSD-3-Clause
# Copyright (c) 2026, The behave authors
# Shared by the bench scripts: behave-sim on a pty in a scratch directory, and a behaved
# config for it with three behaviours. Source it; it sets $dir and $sim_pid.
dir=$(mktemp -d)
start_sim() {  # start_sim BUILD_DIR
  "$1/sim/behave-sim" serve --world config/worlds/seed-arena.toml --link "$dir/create2" > "$dir/sim.out" &
  sim_pid=$!
  until grep -q device: "$dir/sim.out" 2>/dev/null; do sleep 0.1; done
}
write_config() {  # write_config BUILD_DIR EXTRA_SOCKET_LINES > FILE
  cat <<TOML
[robot]
device = "$dir/create2"
[control]
seed = 1
start_mode = "auto"
[socket]
path = "$dir/behaved.sock"
$2
[plugins]
dir = "$PWD/$1/test-plugins"
[[behaviour]]
name = "docking"
plugin = "test_scripted"
[behaviour.params]
propose = "never"
[[behaviour]]
name = "obstacle_avoidance"
plugin = "test_scripted"
[behaviour.params]
propose = "on_bump"
left_mm_s = -100
right_mm_s = 100
[[behaviour]]
name = "wall_following"
plugin = "test_scripted"
[behaviour.params]
left_mm_s = 150
right_mm_s = 140
TOML
}
