name: "r2-chatty-garden-tea"
batch: "reading-r2"
style: "chatty-prose"
description: "We're having tea out in the garden because my neighbour Pauline swore blind the forecast was fine, and for once she was right - the sun came out around three and it's been lovely ever since. The teapot is in the middle of the garden table; it's the one my aunt gave me, I've had it for thirty-odd years and it's never so much as chipped. There are two cups, each sitting on its own saucer, one to the left of the teapot and one to the right. In front of the teapot there's a plate with four shortbread biscuits on it, which were meant to be for the weekend, but never mind. The sugar bowl is behind the teapot with a teaspoon lying just to its left. Pauline's reading glasses are on the table too, right at the edge on the right - she'll be back for them, she always leaves them somewhere."
requests:
  - text: "a biscuit"
    targets: ["biscuit-1", "biscuit-2", "biscuit-3", "biscuit-4"]
  - text: "the cup on the left"
    targets: ["cup-1"]
  - text: "can you pass the sugar"
    targets: ["bowl-1"]
  - text: "Pauline's glasses"
    targets: ["glasses-1"]
objects:
  - id: "teapot-1"
    category: "teapot"
    position: [0.0, 0.45, 0.07]
  - id: "saucer-1"
    category: "saucer"
    position: [-0.2, 0.45, 0.005]
  - id: "cup-1"
    category: "cup"
    position: [-0.2, 0.45, 0.04]
    rests_on: "saucer-1"
  - id: "saucer-2"
    category: "saucer"
    position: [0.2, 0.45, 0.005]
  - id: "cup-2"
    category: "cup"
    position: [0.2, 0.45, 0.04]
    rests_on: "saucer-2"
  - id: "plate-1"
    category: "plate"
    position: [0.0, 0.25, 0.01]
  - id: "biscuit-1"
    category: "biscuit"
    position: [-0.03, 0.22, 0.025]
    rests_on: "plate-1"
    kind: "shortbread"
  - id: "biscuit-2"
    category: "biscuit"
    position: [0.03, 0.22, 0.025]
    rests_on: "plate-1"
    kind: "shortbread"
  - id: "biscuit-3"
    category: "biscuit"
    position: [-0.03, 0.28, 0.025]
    rests_on: "plate-1"
    kind: "shortbread"
  - id: "biscuit-4"
    category: "biscuit"
    position: [0.03, 0.28, 0.025]
    rests_on: "plate-1"
    kind: "shortbread"
  - id: "bowl-1"
    category: "bowl"
    position: [0.0, 0.66, 0.04]
    contents: "sugar"
  - id: "spoon-1"
    category: "teaspoon"
    position: [-0.11, 0.66, 0.005]
  - id: "glasses-1"
    category: "glasses"
    position: [0.48, 0.4, 0.01]
    kind: "reading"
    owner: "pauline"
