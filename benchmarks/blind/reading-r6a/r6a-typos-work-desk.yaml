name: r6a-typos-work-desk
batch: "reading-r6a"
style: "typos"
description: >
  ok so my desk at work: laptop (closed) with my headphnoes sitting on top of it, mug of cofee
  thats gone cold, thre folders stacked up on the left - two blue ones and a green one on top - a
  littel cactus in a pot, teh stapler and one of those desk calenders.
requests:
  - text: "the green folder"
    targets: [folder-3]
  - text: "a blue folder"
    targets: [folder-1, folder-2]
  - text: "the folder at the bottom"
    targets: [folder-1]
  - text: "my laptop"
    targets: [laptop-1]
  - text: "my coffee"
    targets: [mug-1]
  - text: "the cactus"
    targets: [cactus-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.4, 0.01]
    state: closed
  - id: headphones-1
    category: headphones
    position: [0.0, 0.4, 0.04]
    rests_on: laptop-1
  - id: mug-1
    category: mug
    position: [0.35, 0.35, 0.05]
    contents: coffee
    state: cold
  - id: folder-1
    category: folder
    position: [-0.35, 0.4, 0.005]
    color: blue
  - id: folder-2
    category: folder
    position: [-0.35, 0.4, 0.015]
    rests_on: folder-1
    color: blue
  - id: folder-3
    category: folder
    position: [-0.35, 0.4, 0.025]
    rests_on: folder-2
    color: green
  - id: cactus-1
    category: cactus
    position: [0.4, 0.6, 0.06]
    size: little
  - id: stapler-1
    category: stapler
    position: [-0.2, 0.15, 0.03]
  - id: calendar-1
    category: calendar
    position: [0.2, 0.65, 0.06]
    kind: desk
