name: "r2-terse-bathroom-shelf"
batch: "reading-r2"
style: "terse-list"
description: "bathroom shelf, left to right: cup w/ 2 toothbrushes in it (green, white), tube of toothpaste, razor, bar of soap, bottle of shampoo, comb."
requests:
  - text: "the green toothbrush"
    targets: ["tb-green"]
  - text: "something to wash my hair with"
    targets: ["bottle-1"]
  - text: "a toothbrush"
    targets: ["tb-green", "tb-white"]
  - text: "the hairdryer"
    targets: []
objects:
  - id: "cup-1"
    category: "cup"
    position: [-0.3, 0.1, 0.05]
  - id: "tb-green"
    category: "toothbrush"
    position: [-0.31, 0.1, 0.1]
    in: "cup-1"
    color: "green"
  - id: "tb-white"
    category: "toothbrush"
    position: [-0.29, 0.1, 0.1]
    in: "cup-1"
    color: "white"
  - id: "tube-1"
    category: "tube"
    position: [-0.18, 0.1, 0.02]
    contents: "toothpaste"
  - id: "razor-1"
    category: "razor"
    position: [-0.06, 0.1, 0.01]
  - id: "soap-1"
    category: "soap"
    position: [0.06, 0.1, 0.015]
  - id: "bottle-1"
    category: "bottle"
    position: [0.18, 0.1, 0.1]
    contents: "shampoo"
  - id: "comb-1"
    category: "comb"
    position: [0.3, 0.1, 0.005]
