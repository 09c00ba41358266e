name: r5b-typos-home-office
batch: "reading-r5b"
style: "typos"
description: >
  Desk has: my laptop (the sliver one), a mouse pad with a wirless mouse on it,
  3 pens - two blakc and one red, a stapeler, a mug of cofee thats gone cold, a
  pad of sticky notes. Also my headphnoes and a pair of scisors somwhere on the
  right.
requests:
  - text: a black pen
    targets: [pen-1, pen-2]
  - text: a pen
    targets: [pen-1, pen-2, pen-3]
  - text: the mouse
    targets: [mouse-1]
  - text: my coffee
    targets: [mug-1]
  - text: scissors
    targets: [scissors-1]
  - text: the headphones
    targets: [headphones-1]
objects:
  - {id: laptop-1, category: laptop, position: [0.00, 0.40, 0.01], color: silver}
  - {id: mousepad-1, category: mouse pad, position: [0.25, 0.20, 0.002]}
  - {id: mouse-1, category: mouse, position: [0.25, 0.20, 0.02], rests_on: mousepad-1, kind: wireless}
  - {id: pen-1, category: pen, position: [-0.25, 0.15, 0.01], color: black}
  - {id: pen-2, category: pen, position: [-0.21, 0.15, 0.01], color: black}
  - {id: pen-3, category: pen, position: [-0.17, 0.15, 0.01], color: red}
  - {id: stapler-1, category: stapler, position: [-0.40, 0.35, 0.03]}
  - {id: mug-1, category: mug, position: [-0.30, 0.25, 0.05], contents: coffee, state: cold}
  - {id: pad-1, category: sticky notes, position: [-0.10, 0.10, 0.01]}
  - {id: headphones-1, category: headphones, position: [0.35, 0.45, 0.04]}
  - {id: scissors-1, category: scissors, position: [0.42, 0.15, 0.01]}
