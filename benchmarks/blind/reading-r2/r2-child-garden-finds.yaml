name: "r2-child-garden-finds"
batch: "reading-r2"
style: "child"
description: "me and grandpa found stuff in the garden and its on the garden table now. there is four rocks. three rocks is grey and one rock is white and its shiny. the white one is the best one. and there is a snail shell but no snail in it. and two feathers. one feather is black and one feather is black and white. and a pine cone. and grandpas cup of tea is there too. and a bucket, its red."
requests:
  - text: "the white rock"
    targets: ["rock-4"]
  - text: "a feather"
    targets: ["feather-1", "feather-2"]
  - text: "a grey rock"
    targets: ["rock-1", "rock-2", "rock-3"]
  - text: "grandpa's tea"
    targets: ["cup-1"]
objects:
  - id: "rock-1"
    category: "rock"
    position: [-0.25, 0.3, 0.02]
    color: "grey"
  - id: "rock-2"
    category: "rock"
    position: [-0.17, 0.33, 0.02]
    color: "grey"
  - id: "rock-3"
    category: "rock"
    position: [-0.22, 0.4, 0.02]
    color: "grey"
  - id: "rock-4"
    category: "rock"
    position: [-0.12, 0.25, 0.02]
    color: "white"
    finish: "shiny"
  - id: "shell-1"
    category: "shell"
    position: [0.02, 0.3, 0.015]
    kind: "snail"
    state: "empty"
  - id: "feather-1"
    category: "feather"
    position: [0.15, 0.25, 0.002]
    color: "black"
  - id: "feather-2"
    category: "feather"
    position: [0.15, 0.35, 0.002]
    color: "black and white"
  - id: "cone-1"
    category: "pine cone"
    position: [0.05, 0.45, 0.03]
  - id: "cup-1"
    category: "cup"
    position: [0.35, 0.55, 0.05]
    contents: "tea"
    owner: "grandpa"
  - id: "bucket-1"
    category: "bucket"
    position: [-0.4, 0.65, 0.1]
    color: "red"
