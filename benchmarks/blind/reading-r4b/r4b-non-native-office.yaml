name: r4b-non-native-office
batch: "reading-r4b"
style: "non-native"
description: >
  My desk in the office, I describe you. Laptop is in middle, is closed. On the
  laptop is lying my agenda, brown, from leather. Left from laptop there are two cup,
  one with coffee still warm, other one is empty and have a crack. In right side I
  have the printer paper, one pack, still not opened, and over it the stapler. In
  front, near to me, a pen black and one pen what is not working anymore, I must
  throw it. Also one small plant in pot at the back, it is cactus.
requests:
  - text: a pen that actually writes
    targets: [pen-1]
  - text: my coffee
    targets: [cup-1]
  - text: the cracked cup
    targets: [cup-2]
  - text: the printer paper
    targets: [paper-1]
  - text: the brown leather diary
    targets: [planner-1]
  - text: the cactus
    targets: [plant-1]
objects:
  - {id: laptop-1, category: laptop, state: closed, position: [0.0, 0.40, 0.01]}
  - {id: planner-1, category: planner, color: brown, material: leather, rests_on: laptop-1, position: [0.0, 0.40, 0.03]}
  - {id: cup-1, category: cup, contents: coffee, state: warm, position: [-0.35, 0.45, 0.05]}
  - {id: cup-2, category: cup, state: empty, condition: cracked, position: [-0.47, 0.40, 0.05]}
  - {id: paper-1, category: printer paper, state: unopened, position: [0.40, 0.40, 0.025]}
  - {id: stapler-1, category: stapler, rests_on: paper-1, position: [0.40, 0.40, 0.075]}
  - {id: pen-1, category: pen, color: black, position: [-0.05, 0.12, 0.01]}
  - {id: pen-2, category: pen, state: not working, position: [0.05, 0.12, 0.01]}
  - {id: plant-1, category: plant, kind: cactus, size: small, position: [0.30, 0.70, 0.07]}
