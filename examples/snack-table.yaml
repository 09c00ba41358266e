name: snack-table
description: >
  A white toothbrush lies on top of a red apple. Next to the apple are a purple
  chocolate bar and a gold chocolate bar, and beside them stands a white cup with green
  grapes in it.
requests:
  - text: give me something to eat
    targets: [apple-1, choc-1, choc-2, grapes-1]
  - text: hand me the toothbrush
    targets: [toothbrush-1]
  - text: bring me a banana
    targets: []
objects:
  - {id: apple-1, category: apple, position: [-0.20, 0.40, 0.04], color: red}
  - {id: toothbrush-1, category: toothbrush, position: [-0.20, 0.40, 0.09], rests_on: apple-1, color: white}
  - {id: choc-1, category: chocolate bar, position: [-0.09, 0.38, 0.01], color: purple}
  - {id: choc-2, category: chocolate bar, position: [0.03, 0.38, 0.01], color: gold}
  - {id: cup-1, category: cup, position: [0.20, 0.42, 0.05], color: white}
  - {id: grapes-1, category: grapes, position: [0.20, 0.42, 0.06], in: cup-1, color: green}
