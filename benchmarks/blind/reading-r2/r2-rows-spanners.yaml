name: "r2-rows-spanners"
batch: "reading-r2"
style: "rows-grids"
description: "On the bench, eight spanners laid out in a line from the smallest on the left to the largest on the right. In front of them is a shorter row of four sockets, also going small to large from left to right, and the ratchet handle lies just to the right of the sockets. The second spanner in the line is rusty."
requests:
  - text: "the largest spanner"
    targets: ["spanner-8"]
  - text: "the rusty spanner"
    targets: ["spanner-2"]
  - text: "the smallest socket"
    targets: ["socket-1"]
  - text: "a socket"
    targets: ["socket-1", "socket-2", "socket-3", "socket-4"]
objects:
  - id: "spanner-1"
    category: "spanner"
    position: [-0.35, 0.5, 0.006]
    size: 1
  - id: "spanner-2"
    category: "spanner"
    position: [-0.25, 0.5, 0.006]
    size: 2
    state: "rusty"
  - id: "spanner-3"
    category: "spanner"
    position: [-0.15, 0.5, 0.006]
    size: 3
  - id: "spanner-4"
    category: "spanner"
    position: [-0.05, 0.5, 0.006]
    size: 4
  - id: "spanner-5"
    category: "spanner"
    position: [0.05, 0.5, 0.006]
    size: 5
  - id: "spanner-6"
    category: "spanner"
    position: [0.15, 0.5, 0.006]
    size: 6
  - id: "spanner-7"
    category: "spanner"
    position: [0.25, 0.5, 0.006]
    size: 7
  - id: "spanner-8"
    category: "spanner"
    position: [0.35, 0.5, 0.006]
    size: 8
  - id: "socket-1"
    category: "socket"
    position: [-0.15, 0.3, 0.015]
    size: 1
  - id: "socket-2"
    category: "socket"
    position: [-0.07, 0.3, 0.015]
    size: 2
  - id: "socket-3"
    category: "socket"
    position: [0.01, 0.3, 0.015]
    size: 3
  - id: "socket-4"
    category: "socket"
    position: [0.09, 0.3, 0.015]
    size: 4
  - id: "ratchet-1"
    category: "ratchet"
    position: [0.25, 0.3, 0.015]
