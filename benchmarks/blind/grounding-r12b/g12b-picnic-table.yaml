name: g12b-picnic-table
batch: "grounding-r12b"
description: >
  A picnic table in a park. A red cooler sits at one end with a can of Sprite and
  two cans of Bud Light inside it. Spread across the table are a bag of Lay's
  potato chips, a tub of hummus, a bag of carrot sticks, a slice of watermelon, a
  paper plate with two sandwiches on it, a bottle of sunscreen, a can of bug
  spray and a Frisbee.
requests:
  - text: toss me a beer
    kind: category
    targets: [can-2, can-3]
  - text: the mosquitoes are eating me alive out here
    kind: need
    targets: [can-4]
  - text: I'm driving, so a drink with no alcohol please
    kind: negation
    targets: [can-1]
  - text: I'm craving something salty
    kind: property
    targets: [bag-1]
  - text: what can I dunk these carrots in?
    kind: use
    targets: [tub-1]
  - text: something crunchy but, you know, healthy
    kind: combined
    targets: [bag-2]
    why: chips are crunchy but not healthy; carrot sticks are both
  - text: watermelon or chips, whichever's closer
    kind: alternative
    targets: [watermelon-1, bag-1]
  - text: any cold beer in there that isn't Bud Light?
    kind: combined
    targets: []
    why: both beers are Bud Light
objects:
  - {id: cooler-1, category: cooler, color: red, position: [-0.60, 0.40, 0.15]}
  - {id: can-1, category: can, brand: sprite, contents: lemon-lime soda, in: cooler-1, position: [-0.64, 0.38, 0.10]}
  - {id: can-2, category: can, brand: bud light, contents: beer, in: cooler-1, position: [-0.58, 0.42, 0.10]}
  - {id: can-3, category: can, brand: bud light, contents: beer, in: cooler-1, position: [-0.56, 0.36, 0.10]}
  - {id: bag-1, category: bag, brand: lay's, contents: potato chips, position: [-0.30, 0.30, 0.08]}
  - {id: tub-1, category: tub, contents: hummus, position: [-0.12, 0.35, 0.04]}
  - {id: bag-2, category: bag, contents: carrot sticks, position: [-0.02, 0.32, 0.03]}
  - {id: watermelon-1, category: watermelon, state: sliced, position: [0.12, 0.25, 0.03]}
  - {id: plate-1, category: plate, material: paper, position: [0.25, 0.40, 0.01]}
  - {id: sandwich-1, category: sandwich, rests_on: plate-1, position: [0.22, 0.40, 0.03]}
  - {id: sandwich-2, category: sandwich, rests_on: plate-1, position: [0.28, 0.41, 0.03]}
  - {id: bottle-1, category: bottle, contents: sunscreen, position: [0.42, 0.20, 0.08]}
  - {id: can-4, category: spray can, contents: bug spray, position: [0.50, 0.28, 0.09]}
  - {id: frisbee-1, category: frisbee, position: [0.55, 0.50, 0.01]}
