name: g5b-break-room
batch: "grounding-r5b"
description: >
  An office break room table with a Keurig coffee maker, a box of K-cup
  coffee pods, a jar of Coffee-mate creamer, a box of Lipton tea bags, a
  stack of paper cups, a plate with two glazed donuts, a bottle of Dasani
  water, a can of LaCroix, a bag of microwave popcorn, a plastic fork, a roll
  of paper towels, and a lunch bag with "Dave" written on it.
requests:
  - text: "Is there anything to eat around here?"
    kind: category
    targets: [donut-1, donut-2, popcorn-1]
    why: "The donuts and the popcorn are up for grabs; Dave's lunch bag is his."
  - text: "Hand me the Lipton."
    kind: brand
    targets: [box-2]
  - text: "Anything bubbly?"
    kind: property
    targets: [can-1]
  - text: "Oh no, I just knocked coffee all over my keyboard!"
    kind: need
    targets: [towels-1]
  - text: "Any drink besides the LaCroix."
    kind: negation
    targets: [bottle-1]
    why: "The coffee pods and tea bags still need brewing; the Dasani is the other drink."
  - text: "That's Dave's, can you bring it over? I'll stick it in the fridge for him."
    kind: reference
    targets: [lunchbag-1]
  - text: "Tea or coffee, I'm not fussy."
    kind: alternative
    targets: [box-1, box-2]
  - text: "Is there a plastic spoon?"
    kind: combined
    targets: []
    why: "The only plastic cutlery is a fork."
objects:
  - id: keurig-1
    category: coffee maker
    brand: keurig
    position: [-0.45, 0.60, 0.18]
  - id: box-1
    category: box
    contents: coffee pods
    position: [-0.25, 0.55, 0.06]
  - id: jar-1
    category: jar
    contents: creamer
    brand: coffee-mate
    position: [-0.15, 0.50, 0.07]
  - id: box-2
    category: box
    contents: tea bags
    brand: lipton
    position: [-0.05, 0.55, 0.05]
  - id: cups-1
    category: paper cups
    position: [0.10, 0.60, 0.08]
  - id: plate-1
    category: plate
    position: [0.00, 0.25, 0.01]
  - id: donut-1
    category: donut
    kind: glazed
    position: [-0.03, 0.25, 0.03]
    rests_on: plate-1
  - id: donut-2
    category: donut
    kind: glazed
    position: [0.03, 0.26, 0.03]
    rests_on: plate-1
  - id: bottle-1
    category: bottle
    contents: water
    brand: dasani
    position: [0.25, 0.40, 0.10]
  - id: can-1
    category: can
    contents: sparkling water
    brand: lacroix
    position: [0.35, 0.42, 0.06]
  - id: popcorn-1
    category: bag
    contents: microwave popcorn
    position: [0.20, 0.20, 0.01]
  - id: fork-1
    category: fork
    material: plastic
    position: [-0.20, 0.15, 0.005]
  - id: towels-1
    category: paper towels
    position: [0.45, 0.60, 0.12]
  - id: lunchbag-1
    category: lunch bag
    label: dave
    position: [-0.40, 0.25, 0.10]
