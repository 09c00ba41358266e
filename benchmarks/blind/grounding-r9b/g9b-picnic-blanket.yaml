name: g9b-picnic-blanket
batch: "grounding-r9b"
description: >
  A picnic spread on a folding table in the park. There is a cooler with a can
  of Sprite and a bottle of Snapple lemon iced tea inside, and a warm can of
  Dr Pepper sitting on the table. A bag of Lay's chips, a turkey sandwich in
  plastic wrap, a container of strawberries, and a peach are out. A bottle of
  Off! bug spray, a tube of sunscreen, and a frisbee lie at the end.
requests:
  - text: the mosquitoes are eating me alive
    kind: need
    targets: [spray-1]
  - text: something salty to snack on
    kind: property
    targets: [bag-1]
  - text: a cold drink, whichever, just not the Sprite
    kind: combined
    targets: [bottle-1]
    why: the Dr Pepper is warm, so only the Snapple is cold and not Sprite
  - text: that one sitting out in the sun, open it for me
    kind: reference
    targets: [can-2]
    why: the Dr Pepper is the drink left out on the table
  - text: a peach or some strawberries, I don't mind
    kind: alternative
    targets: [peach-1, container-1]
  - text: any beer in here?
    kind: category
    targets: []
    why: there are soft drinks and tea but no beer
  - text: I'm getting burnt, my shoulders are red
    kind: need
    targets: [tube-1]
objects:
  - {id: cooler-1, category: cooler, position: [-0.40, 0.30, 0.15]}
  - {id: can-1, category: can, brand: sprite, contents: lemon-lime soda, state: cold, in: cooler-1, position: [-0.42, 0.30, 0.10]}
  - {id: bottle-1, category: bottle, brand: snapple, contents: iced tea, flavor: lemon, state: cold, in: cooler-1, position: [-0.38, 0.30, 0.12]}
  - {id: can-2, category: can, brand: dr pepper, contents: soda, state: warm, position: [-0.15, 0.20, 0.06]}
  - {id: bag-1, category: bag, brand: lay's, contents: potato chips, position: [0.00, 0.30, 0.05]}
  - {id: sandwich-1, category: sandwich, kind: turkey, position: [0.10, 0.15, 0.03]}
  - {id: container-1, category: container, contents: strawberries, position: [0.20, 0.25, 0.04]}
  - {id: peach-1, category: peach, position: [0.25, 0.12, 0.04]}
  - {id: spray-1, category: bug spray, brand: off!, position: [0.40, 0.30, 0.08]}
  - {id: tube-1, category: sunscreen, position: [0.45, 0.20, 0.02]}
  - {id: frisbee-1, category: frisbee, position: [0.50, 0.45, 0.01]}
