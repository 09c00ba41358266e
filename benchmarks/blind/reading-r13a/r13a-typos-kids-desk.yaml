name: r13a-typos-kids-desk
batch: "reading-r13a"
style: "typos"
description: >
  On Sams desk theres a glitery pencil case, a glass of milk half finsihed,
  three lego figures (a poilce man, a knight and an astronuat), a pile of 3
  comics with the Beano on top, a nightlight shapped like a moon and a pair of
  socks wich are dirty!! no idea why they're on the desk.
requests:
  - text: "the astronaut"
    targets: [figure-3]
  - text: "a lego man"
    targets: [figure-1, figure-2, figure-3]
  - text: "the beano"
    targets: [comic-3]
  - text: "a comic"
    targets: [comic-1, comic-2, comic-3]
  - text: "his milk"
    targets: [glass-1]
  - text: "the dirty socks"
    targets: [socks-1]
objects:
  - id: case-1
    category: pencil case
    position: [-0.35, 0.30, 0.02]
    pattern: glittery
  - id: glass-1
    category: glass
    position: [-0.15, 0.50, 0.06]
    contents: milk
    state: half finished
  - id: figure-1
    category: figure
    position: [0.05, 0.25, 0.02]
    brand: lego
    kind: police man
  - id: figure-2
    category: figure
    position: [0.09, 0.25, 0.02]
    brand: lego
    kind: knight
  - id: figure-3
    category: figure
    position: [0.13, 0.25, 0.02]
    brand: lego
    kind: astronaut
  - id: comic-1
    category: comic
    position: [0.35, 0.40, 0.002]
  - id: comic-2
    category: comic
    position: [0.35, 0.40, 0.006]
    rests_on: comic-1
  - id: comic-3
    category: comic
    position: [0.35, 0.40, 0.010]
    rests_on: comic-2
    title: the beano
  - id: nightlight-1
    category: nightlight
    position: [0.00, 0.65, 0.06]
    shape: moon
  - id: socks-1
    category: socks
    position: [0.40, 0.15, 0.01]
    state: dirty
