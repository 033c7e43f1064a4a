// A tiny sweep folder's two files, written by hand in polywall sweep's format: a polygon_wall study and a
// potential study on one scenario, 2 x 2 runs each.
//
//   wall (k_w, H)        0.5                 2
//     0.4              free, detour 1.01    3 wall robot-steps, detour 1.003
//     0.8              free, detour 1.005   diverged
//   pot (k_o, sigma_o)   1                   2
//     400              5 pair-steps         10 wall robot-steps
//     800              1 wall robot-step    free, detour 1.004
#pragma once

#include <string>

namespace polywall::report::fixture {

inline std::string plan() {
  return R"({
  "name": "tiny",
  "description": "two studies <b>",
  "sweep_file": "/sweeps/tiny.json",
  "studies": [
    {"name": "wall", "method": "polygon_wall", "base": "/s/three.json", "scenario": "paper-three-obstacles",
     "axes": [{"path": "methods.polygon_wall.k_w", "scale": "log", "values": [0.4, 0.8], "base_value": 0.4},
              {"path": "methods.polygon_wall.H", "scale": "list", "values": [0.5, 2], "base_value": 1}]},
    {"name": "pot", "method": "potential", "base": "/s/three.json", "scenario": "paper-three-obstacles",
     "axes": [{"path": "methods.potential.k_o", "scale": "list", "values": [400, 800], "base_value": 800},
              {"path": "methods.potential.sigma_o", "scale": "list", "values": [1, 2], "base_value": null}]}
  ],
  "runs": [
    {"index": 0, "study": "wall", "method": "polygon_wall", "values": {"methods.polygon_wall.k_w": 0.4, "methods.polygon_wall.H": 0.5}, "run_id": "id0000"},
    {"index": 1, "study": "wall", "method": "polygon_wall", "values": {"methods.polygon_wall.k_w": 0.4, "methods.polygon_wall.H": 2}, "run_id": "id0001"},
    {"index": 2, "study": "wall", "method": "polygon_wall", "values": {"methods.polygon_wall.k_w": 0.8, "methods.polygon_wall.H": 0.5}, "run_id": "id0002"},
    {"index": 3, "study": "wall", "method": "polygon_wall", "values": {"methods.polygon_wall.k_w": 0.8, "methods.polygon_wall.H": 2}, "run_id": "id0003"},
    {"index": 4, "study": "pot", "method": "potential", "values": {"methods.potential.k_o": 400, "methods.potential.sigma_o": 1}, "run_id": "id0004"},
    {"index": 5, "study": "pot", "method": "potential", "values": {"methods.potential.k_o": 400, "methods.potential.sigma_o": 2}, "run_id": "id0005"},
    {"index": 6, "study": "pot", "method": "potential", "values": {"methods.potential.k_o": 800, "methods.potential.sigma_o": 1}, "run_id": "id0006"},
    {"index": 7, "study": "pot", "method": "potential", "values": {"methods.potential.k_o": 800, "methods.potential.sigma_o": 2}, "run_id": "id0007"}
  ]
})";
}

inline std::string results() {
  return "index,study,method,run_id,status,methods.polygon_wall.k_w,methods.polygon_wall.H,methods.potential."
         "k_o,"
         "methods.potential.sigma_o,robot_robot.min_distance,robot_robot.collision_pair_steps,"
         "robot_obstacle.min_distance,robot_obstacle.collision_robot_steps,detour.mean,tunable_parameters\n"
         "0,wall,polygon_wall,id0000,ok,0.4,0.5,,,0.21,0,0.15,0,1.01,2\n"
         "1,wall,polygon_wall,id0001,ok,0.4,2,,,0.22,0,0.09,3,1.003,2\n"
         "2,wall,polygon_wall,id0002,ok,0.8,0.5,,,0.2,0,0.2,0,1.005,2\n"
         "3,wall,polygon_wall,id0003,diverged,0.8,2,,,,,,,,\n"
         "4,\"pot\",potential,id0004,ok,,,400,1,0.15,5,0.12,0,1.002,10\n"
         "5,pot,potential,id0005,ok,,,400,2,0.21,0,-0.1,10,1.003,10\n"
         "6,pot,potential,id0006,ok,,,800,1,0.22,0,0.08,1,1.001,10\n"
         "7,pot,potential,id0007,ok,,,800,2,0.23,0,0.14,0,1.004,10\n";
}

}  // namespace polywall::report::fixture
