name: "r3b-typos-dj-booth"
style: "typos"
batch: "reading-r3b"
description: >
  dj both: laptop in the midle with a pair of headphnoes on top of it, two usb
  stciks (one red, one balck) on the lfet, a bottel of water and a glass of
  wnie on the rihgt. the mixer is at teh front
requests:
  - text: "the black usb stick"
    targets: ["usb-2"]
  - text: "my headphones"
    targets: ["headphones-1"]
  - text: "the laptop"
    targets: ["laptop-1"]
  - text: "the wine"
    targets: ["glass-1"]
  - text: "a usb stick"
    targets: ["usb-1", "usb-2"]
objects:
  - id: "laptop-1"
    category: "laptop"
    position: [0.0, 0.45, 0.01]
  - id: "headphones-1"
    category: "headphones"
    position: [0.0, 0.45, 0.04]
    rests_on: "laptop-1"
  - id: "usb-1"
    category: "usb stick"
    position: [-0.4, 0.4, 0.005]
    color: "red"
  - id: "usb-2"
    category: "usb stick"
    position: [-0.35, 0.4, 0.005]
    color: "black"
  - id: "bottle-1"
    category: "bottle"
    position: [0.35, 0.45, 0.1]
    contents: "water"
  - id: "glass-1"
    category: "glass"
    position: [0.45, 0.4, 0.07]
    contents: "wine"
  - id: "mixer-1"
    category: "mixer"
    position: [0.0, 0.15, 0.03]
