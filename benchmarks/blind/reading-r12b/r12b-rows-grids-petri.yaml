name: r12b-rows-grids-petri
batch: "reading-r12b"
style: "rows-grids"
description: >
  Eight petri dishes are laid out on the lab bench in a grid, two rows of four.
  The back row is labelled A and the front row B. In the back row the second
  dish is contaminated. In the front row the first and the last dishes are
  empty. The dishes in the leftmost column have red lids; all the others have
  clear lids. Off to the right, three pipettes lie in a line from front to back,
  shortest to longest.
requests:
  - text: the contaminated dish
    targets: [dish-a2]
  - text: an empty dish
    targets: [dish-b1, dish-b4]
  - text: a dish with a red lid
    targets: [dish-a1, dish-b1]
  - text: the longest pipette
    targets: [pipette-3]
  - text: the third dish in the back row
    targets: [dish-a3]
  - text: one of the B dishes
    targets: [dish-b1, dish-b2, dish-b3, dish-b4]
objects:
  - id: dish-a1
    category: petri dish
    position: [-0.3, 0.5, 0.01]
    label: a
    lid_color: red
  - id: dish-a2
    category: petri dish
    position: [-0.18, 0.5, 0.01]
    label: a
    lid_color: clear
    state: contaminated
  - id: dish-a3
    category: petri dish
    position: [-0.06, 0.5, 0.01]
    label: a
    lid_color: clear
  - id: dish-a4
    category: petri dish
    position: [0.06, 0.5, 0.01]
    label: a
    lid_color: clear
  - id: dish-b1
    category: petri dish
    position: [-0.3, 0.38, 0.01]
    label: b
    lid_color: red
    state: empty
  - id: dish-b2
    category: petri dish
    position: [-0.18, 0.38, 0.01]
    label: b
    lid_color: clear
  - id: dish-b3
    category: petri dish
    position: [-0.06, 0.38, 0.01]
    label: b
    lid_color: clear
  - id: dish-b4
    category: petri dish
    position: [0.06, 0.38, 0.01]
    label: b
    lid_color: clear
    state: empty
  - id: pipette-1
    category: pipette
    position: [0.35, 0.3, 0.01]
    size: 1
  - id: pipette-2
    category: pipette
    position: [0.35, 0.42, 0.01]
    size: 2
  - id: pipette-3
    category: pipette
    position: [0.35, 0.54, 0.01]
    size: 3
