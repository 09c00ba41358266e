name: r1-cont-stove-pot
batch: reading-r1
style: containers
description: "A pot with a lid on it, and two potatoes inside the pot. Next to it, on the left, a frying pan with one egg in it. Behind them, a tray with three cups of tea on it."
requests:
  - text: "a potato"
    targets: ["potato-1", "potato-2"]
  - text: "the lid"
    targets: ["lid-1"]
  - text: "a cup of tea"
    targets: ["cup-1", "cup-2", "cup-3"]
  - text: "the egg"
    targets: ["egg-1"]
objects:
  - {id: "pot-1", category: "pot", position: [0.15, 0.35, 0.07]}
  - {id: "lid-1", category: "lid", position: [0.15, 0.35, 0.145], rests_on: "pot-1"}
  - {id: "potato-1", category: "potato", position: [0.13, 0.35, 0.03], in: "pot-1"}
  - {id: "potato-2", category: "potato", position: [0.17, 0.35, 0.03], in: "pot-1"}
  - {id: "pan-1", category: "frying pan", position: [-0.18, 0.35, 0.02]}
  - {id: "egg-1", category: "egg", position: [-0.18, 0.35, 0.03], in: "pan-1"}
  - {id: "tray-1", category: "tray", position: [0.0, 0.62, 0.01]}
  - {id: "cup-1", category: "cup", position: [-0.1, 0.62, 0.05], rests_on: "tray-1", contents: "tea"}
  - {id: "cup-2", category: "cup", position: [0.0, 0.62, 0.05], rests_on: "tray-1", contents: "tea"}
  - {id: "cup-3", category: "cup", position: [0.1, 0.62, 0.05], rests_on: "tray-1", contents: "tea"}
