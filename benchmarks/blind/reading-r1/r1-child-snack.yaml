name: r1-child-snack
batch: reading-r1
style: child
description: "mommy gave me a apple and i only ate half. and there is my cup with milk. and two cookies on a plate. one cookie is broke. the other one is not broke. i want the not broke one."
requests:
  - text: "a cookie"
    targets: ["cookie-1", "cookie-2"]
  - text: "the broken cookie"
    targets: ["cookie-1"]
  - text: "something to drink"
    targets: ["cup-1"]
  - text: "the apple"
    targets: ["apple-1"]
objects:
  - {id: "apple-1", category: "apple", position: [-0.2, 0.4, 0.035], state: "half-eaten"}
  - {id: "cup-1", category: "cup", position: [0.2, 0.45, 0.05], contents: "milk"}
  - {id: "plate-1", category: "plate", position: [0.0, 0.35, 0.01]}
  - {id: "cookie-1", category: "cookie", position: [-0.03, 0.35, 0.02], rests_on: "plate-1", state: "broken"}
  - {id: "cookie-2", category: "cookie", position: [0.04, 0.35, 0.02], rests_on: "plate-1", state: "whole"}
