name: r14a-typos-home-office
batch: "reading-r14a"
style: "typos"
description: >
  ok so my desk: labtop in the midle with the charger plugged into it at the
  back. On the rigth theres a stak of three folders, red on the bottom then
  grean then yelow, and the stappler is sitting on top of them. three pens
  next to the labtop, a blak one and two blue. My headphnes are hanging off
  the lamp (back left). Also a half eaten sandwhich on a napkin, dont judge
  me.
requests:
  - text: a blue pen
    targets: [pen-2, pen-3]
  - text: any pen
    targets: [pen-1, pen-2, pen-3]
  - text: the green folder
    targets: [folder-2]
  - text: my headphones
    targets: [headphones-1]
  - text: the sandwich
    targets: [sandwich-1]
  - text: a napkin
    targets: [napkin-1]
  - text: the stapler
    targets: [stapler-1]
objects:
  - id: laptop-1
    category: laptop
    position: [0.0, 0.40, 0.01]
  - id: charger-1
    category: charger
    position: [0.0, 0.65, 0.015]
  - id: folder-1
    category: folder
    position: [0.40, 0.40, 0.005]
    color: red
  - id: folder-2
    category: folder
    position: [0.40, 0.40, 0.015]
    rests_on: folder-1
    color: green
  - id: folder-3
    category: folder
    position: [0.40, 0.40, 0.025]
    rests_on: folder-2
    color: yellow
  - id: stapler-1
    category: stapler
    position: [0.40, 0.40, 0.055]
    rests_on: folder-3
  - id: pen-1
    category: pen
    position: [0.20, 0.30, 0.005]
    color: black
  - id: pen-2
    category: pen
    position: [0.22, 0.26, 0.005]
    color: blue
  - id: pen-3
    category: pen
    position: [0.24, 0.22, 0.005]
    color: blue
  - id: lamp-1
    category: lamp
    position: [-0.45, 0.60, 0.20]
  - id: headphones-1
    category: headphones
    position: [-0.45, 0.60, 0.32]
    rests_on: lamp-1
  - id: napkin-1
    category: napkin
    position: [-0.25, 0.20, 0.002]
  - id: sandwich-1
    category: sandwich
    position: [-0.25, 0.20, 0.025]
    rests_on: napkin-1
    state: half eaten
