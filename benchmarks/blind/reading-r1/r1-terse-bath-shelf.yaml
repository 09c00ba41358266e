name: r1-terse-bath-shelf
batch: reading-r1
style: terse-list
description: "Bathroom shelf, left to right: cup w/ 2 toothbrushes (green, white), tube of toothpaste, bar of soap, blue towel, folded."
requests:
  - text: "the green toothbrush"
    targets: ["tb-green"]
  - text: "a towel"
    targets: ["towel-1"]
  - text: "something to wash my hands with"
    targets: ["soap-1"]
  - text: "the toothpaste"
    targets: ["tube-1"]
objects:
  - {id: "cup-1", category: "cup", position: [-0.3, 0.3, 0.05]}
  - {id: "tb-green", category: "toothbrush", position: [-0.305, 0.3, 0.09], in: "cup-1", color: "green"}
  - {id: "tb-white", category: "toothbrush", position: [-0.295, 0.31, 0.09], in: "cup-1", color: "white"}
  - {id: "tube-1", category: "tube", position: [-0.12, 0.3, 0.02], contents: "toothpaste"}
  - {id: "soap-1", category: "soap", position: [0.05, 0.3, 0.015]}
  - {id: "towel-1", category: "towel", position: [0.25, 0.3, 0.03], color: "blue", state: "folded"}
