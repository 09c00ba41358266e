name: r8a-rows-grids-lab
batch: "reading-r8a"
style: "rows-grids"
description: >
  Nine petri dishes are laid out in a three-by-three grid on the lab bench. The left column has red
  labels, the middle column yellow and the right column green. The front row are the controls, the
  middle row are treated, and the back row dishes are still empty. The dish right in the centre of
  the grid is cracked, so don't use it. To the right of the grid there's a marker pen and a pair of
  tweezers.
requests:
  - text: a control dish
    targets: [dish-1a, dish-1b, dish-1c]
  - text: the treated dish with the green label
    targets: [dish-2c]
  - text: the cracked dish
    targets: [dish-2b]
  - text: one of the empty dishes
    targets: [dish-3a, dish-3b, dish-3c]
  - text: the dish in the back left corner
    targets: [dish-3a]
  - text: a dish with a yellow label
    targets: [dish-1b, dish-2b, dish-3b]
  - text: the tweezers
    targets: [tweezers-1]
objects:
  - {id: dish-1a, category: petri dish, position: [-0.25, 0.20, 0.01], label: red, kind: control}
  - {id: dish-1b, category: petri dish, position: [-0.12, 0.20, 0.01], label: yellow, kind: control}
  - {id: dish-1c, category: petri dish, position: [0.01, 0.20, 0.01], label: green, kind: control}
  - {id: dish-2a, category: petri dish, position: [-0.25, 0.33, 0.01], label: red, kind: treated}
  - {id: dish-2b, category: petri dish, position: [-0.12, 0.33, 0.01], label: yellow, kind: treated, state: cracked}
  - {id: dish-2c, category: petri dish, position: [0.01, 0.33, 0.01], label: green, kind: treated}
  - {id: dish-3a, category: petri dish, position: [-0.25, 0.46, 0.01], label: red, state: empty}
  - {id: dish-3b, category: petri dish, position: [-0.12, 0.46, 0.01], label: yellow, state: empty}
  - {id: dish-3c, category: petri dish, position: [0.01, 0.46, 0.01], label: green, state: empty}
  - {id: marker-1, category: marker, position: [0.20, 0.30, 0.01]}
  - {id: tweezers-1, category: tweezers, position: [0.25, 0.38, 0.005]}
