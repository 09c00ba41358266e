name: r6a-operator-notes-kitchen
batch: "reading-r6a"
style: "operator-notes"
description: >
  Kitchen table, 10 items. Back row, left to right: kettle, toaster, bread bin. Chopping board
  centre front with a loaf on it. Bread knife right of the board, blade pointing away. Butter
  dish right of the knife, covered. Two mugs front left: white one nearest the edge, green one
  directly behind it. Teaspoon inside the green mug.
requests:
  - text: "a mug"
    targets: [mug-1, mug-2]
  - text: "the mug further back"
    targets: [mug-2]
  - text: "the teaspoon"
    targets: [spoon-1]
  - text: "the loaf"
    targets: [loaf-1]
  - text: "the chopping board"
    targets: [board-1]
  - text: "the thing in the middle of the back row"
    targets: [toaster-1]
  - text: "the butter"
    targets: [dish-1]
objects:
  - id: kettle-1
    category: kettle
    position: [-0.35, 0.7, 0.12]
  - id: toaster-1
    category: toaster
    position: [0.0, 0.7, 0.1]
  - id: bin-1
    category: bread bin
    position: [0.35, 0.7, 0.1]
  - id: board-1
    category: chopping board
    position: [0.0, 0.3, 0.01]
  - id: loaf-1
    category: loaf
    position: [0.0, 0.3, 0.07]
    rests_on: board-1
  - id: knife-1
    category: bread knife
    position: [0.22, 0.3, 0.005]
  - id: dish-1
    category: butter dish
    position: [0.38, 0.3, 0.03]
    state: covered
  - id: mug-1
    category: mug
    position: [-0.32, 0.12, 0.05]
    color: white
  - id: mug-2
    category: mug
    position: [-0.32, 0.26, 0.05]
    color: green
  - id: spoon-1
    category: teaspoon
    position: [-0.32, 0.26, 0.07]
    in: mug-2
