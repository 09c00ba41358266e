name: r1-brand-lego
batch: reading-r1
style: brands
description: "On the play table: a Lego fire truck, three loose Lego bricks (red, yellow, yellow) lying to the right of the truck, a Barbie doll behind it, and a Crayola marker at the front."
requests:
  - text: "a yellow Lego brick"
    targets: ["brick-2", "brick-3"]
  - text: "the Barbie"
    targets: ["doll-1"]
  - text: "the fire truck"
    targets: ["truck-1"]
  - text: "something to draw with"
    targets: ["marker-1"]
objects:
  - {id: "truck-1", category: "fire truck", position: [-0.1, 0.45, 0.05], brand: "lego"}
  - {id: "brick-1", category: "brick", position: [0.1, 0.45, 0.01], brand: "lego", color: "red"}
  - {id: "brick-2", category: "brick", position: [0.15, 0.45, 0.01], brand: "lego", color: "yellow"}
  - {id: "brick-3", category: "brick", position: [0.2, 0.45, 0.01], brand: "lego", color: "yellow"}
  - {id: "doll-1", category: "doll", position: [-0.1, 0.65, 0.03], brand: "barbie"}
  - {id: "marker-1", category: "marker", position: [0.0, 0.22, 0.01], brand: "crayola"}
