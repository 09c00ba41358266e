name: r1-ops-cups-bowls
batch: reading-r1
style: operator-notes
description: "Row A: 4 cups, spaced ~10 cm centre to centre, 20 cm from front edge, centred on the table. Colours L->R: red, red, green, white. Row B: 3 bowls, 15 cm behind row A, spacing 15 cm, centred, all grey. Sponge 10 cm right of the rightmost cup, same line as row A."
requests:
  - text: "the green cup"
    targets: ["cup-3"]
  - text: "a red cup"
    targets: ["cup-1", "cup-2"]
  - text: "the middle bowl"
    targets: ["bowl-2"]
  - text: "something to clean with"
    targets: ["sponge-1"]
objects:
  - {id: "cup-1", category: "cup", position: [-0.15, 0.2, 0.05], color: "red"}
  - {id: "cup-2", category: "cup", position: [-0.05, 0.2, 0.05], color: "red"}
  - {id: "cup-3", category: "cup", position: [0.05, 0.2, 0.05], color: "green"}
  - {id: "cup-4", category: "cup", position: [0.15, 0.2, 0.05], color: "white"}
  - {id: "bowl-1", category: "bowl", position: [-0.15, 0.35, 0.035], color: "grey"}
  - {id: "bowl-2", category: "bowl", position: [0.0, 0.35, 0.035], color: "grey"}
  - {id: "bowl-3", category: "bowl", position: [0.15, 0.35, 0.035], color: "grey"}
  - {id: "sponge-1", category: "sponge", position: [0.25, 0.2, 0.015]}
