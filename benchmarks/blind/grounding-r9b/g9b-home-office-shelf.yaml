name: g9b-home-office-shelf
batch: "grounding-r9b"
description: >
  A home office shelf. There is a box of paper clips, a box of Post-it notes, a
  yellow highlighter, a pink highlighter, a roll of packing tape, and a metal
  letter opener. A small cardboard box from Amazon, still taped shut, sits on the
  right. There are a pair of AirPods in their case, a USB cable, and a pack of
  AA Duracell batteries. A bottle of Purell hand sanitizer stands at the end.
requests:
  - text: something I can open this box with
    kind: use
    targets: [opener-1]
  - text: that package there, bring it over
    kind: reference
    targets: [box-3]
  - text: a highlighter, anything but the pink
    kind: negation
    targets: [highlighter-1]
  - text: I need to stick a reminder on the monitor
    kind: use
    targets: [box-2]
  - text: the remote's dead, what've we got
    kind: need
    targets: [pack-1]
  - text: paper clips or a stapler, I need to keep these pages together
    kind: alternative
    targets: [box-1]
    why: there is no stapler, but the paper clips fit
  - text: do we have any envelopes
    kind: category
    targets: []
    why: no envelopes on the shelf
objects:
  - {id: box-1, category: box, contents: paper clips, position: [-0.40, 0.20, 0.02]}
  - {id: box-2, category: sticky notes, brand: post-it, position: [-0.30, 0.20, 0.02]}
  - {id: highlighter-1, category: highlighter, color: yellow, position: [-0.20, 0.15, 0.01]}
  - {id: highlighter-2, category: highlighter, color: pink, position: [-0.15, 0.15, 0.01]}
  - {id: tape-1, category: packing tape, position: [-0.05, 0.25, 0.03]}
  - {id: opener-1, category: letter opener, material: metal, position: [0.05, 0.15, 0.01]}
  - {id: box-3, category: box, brand: amazon, material: cardboard, state: sealed, position: [0.40, 0.30, 0.08]}
  - {id: case-1, category: earbuds case, brand: airpods, position: [0.15, 0.10, 0.02]}
  - {id: cable-1, category: cable, kind: usb, position: [0.20, 0.25, 0.01]}
  - {id: pack-1, category: batteries, brand: duracell, kind: aa, position: [0.28, 0.15, 0.01]}
  - {id: bottle-1, category: bottle, brand: purell, contents: hand sanitizer, position: [0.50, 0.15, 0.09]}
