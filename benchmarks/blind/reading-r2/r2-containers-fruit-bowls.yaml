name: "r2-containers-fruit-bowls"
batch: "reading-r2"
style: "containers"
description: "Two bowls on the kitchen table. The white bowl on the left has three apples in it, two green and one red. The glass bowl on the right holds four plums and a peach. Between the two bowls is a jar of honey. Behind them there's a saucepan with its lid on, and inside the saucepan are two eggs."
requests:
  - text: "a green apple"
    targets: ["apple-1", "apple-2"]
  - text: "the peach"
    targets: ["peach-1"]
  - text: "an egg"
    targets: ["egg-1", "egg-2"]
  - text: "the honey"
    targets: ["jar-1"]
objects:
  - id: "bowl-white"
    category: "bowl"
    position: [-0.22, 0.4, 0.04]
    color: "white"
  - id: "apple-1"
    category: "apple"
    position: [-0.25, 0.39, 0.05]
    in: "bowl-white"
    color: "green"
  - id: "apple-2"
    category: "apple"
    position: [-0.19, 0.39, 0.05]
    in: "bowl-white"
    color: "green"
  - id: "apple-3"
    category: "apple"
    position: [-0.22, 0.43, 0.05]
    in: "bowl-white"
    color: "red"
  - id: "bowl-glass"
    category: "bowl"
    position: [0.22, 0.4, 0.04]
    material: "glass"
  - id: "plum-1"
    category: "plum"
    position: [0.18, 0.38, 0.04]
    in: "bowl-glass"
  - id: "plum-2"
    category: "plum"
    position: [0.22, 0.37, 0.04]
    in: "bowl-glass"
  - id: "plum-3"
    category: "plum"
    position: [0.26, 0.38, 0.04]
    in: "bowl-glass"
  - id: "plum-4"
    category: "plum"
    position: [0.19, 0.43, 0.04]
    in: "bowl-glass"
  - id: "peach-1"
    category: "peach"
    position: [0.25, 0.43, 0.05]
    in: "bowl-glass"
  - id: "jar-1"
    category: "jar"
    position: [0.0, 0.4, 0.06]
    contents: "honey"
  - id: "pan-1"
    category: "saucepan"
    position: [0.0, 0.68, 0.06]
  - id: "lid-1"
    category: "lid"
    position: [0.0, 0.68, 0.125]
    rests_on: "pan-1"
  - id: "egg-1"
    category: "egg"
    position: [-0.03, 0.68, 0.03]
    in: "pan-1"
  - id: "egg-2"
    category: "egg"
    position: [0.03, 0.68, 0.03]
    in: "pan-1"
