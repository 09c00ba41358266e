name: "r3b-digits-bar-counter"
style: "digits"
batch: "reading-r3b"
description: >
  End of the bar, left to right: 4 pint glasses, 2 full of lager, 1 half full
  of Guinness, 1 empty. Then 3 beer mats stacked up, 1 bowl of peanuts, 2
  lemons on a chopping board and 1 bar knife next to the board.
requests:
  - text: "the empty glass"
    targets: ["glass-4"]
  - text: "a full pint of lager"
    targets: ["glass-1", "glass-2"]
  - text: "the top beer mat"
    targets: ["mat-3"]
  - text: "a lemon"
    targets: ["lemon-1", "lemon-2"]
  - text: "the chopping board"
    targets: ["board-1"]
objects:
  - id: "glass-1"
    category: "glass"
    position: [-0.5, 0.4, 0.08]
    kind: "pint"
    contents: "lager"
    state: "full"
  - id: "glass-2"
    category: "glass"
    position: [-0.4, 0.4, 0.08]
    kind: "pint"
    contents: "lager"
    state: "full"
  - id: "glass-3"
    category: "glass"
    position: [-0.3, 0.4, 0.08]
    kind: "pint"
    contents: "guinness"
    state: "half full"
  - id: "glass-4"
    category: "glass"
    position: [-0.2, 0.4, 0.08]
    kind: "pint"
    state: "empty"
  - id: "mat-1"
    category: "beer mat"
    position: [-0.05, 0.4, 0.001]
  - id: "mat-2"
    category: "beer mat"
    position: [-0.05, 0.4, 0.003]
    rests_on: "mat-1"
  - id: "mat-3"
    category: "beer mat"
    position: [-0.05, 0.4, 0.005]
    rests_on: "mat-2"
  - id: "bowl-1"
    category: "bowl"
    position: [0.1, 0.4, 0.03]
    contents: "peanuts"
  - id: "board-1"
    category: "chopping board"
    position: [0.3, 0.4, 0.01]
  - id: "lemon-1"
    category: "lemon"
    position: [0.27, 0.4, 0.05]
    rests_on: "board-1"
  - id: "lemon-2"
    category: "lemon"
    position: [0.33, 0.4, 0.05]
    rests_on: "board-1"
  - id: "knife-1"
    category: "knife"
    position: [0.45, 0.4, 0.005]
    kind: "bar"
