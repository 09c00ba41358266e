name: r9b-digits-office
batch: "reading-r9b"
style: "digits"
description: >
  Desk inventory after the meeting: 4 coffee cups (1 still half full), a couple of
  highlighters, one yellow and one pink, 2 laptops, 1 HDMI cable and a dozen-ish printouts in
  one loose pile, call it 1 pile. Oh and 3 name badges.
requests:
  - text: the half full cup
    targets: [cup-1]
  - text: a coffee cup
    targets: [cup-1, cup-2, cup-3, cup-4]
  - text: the pink highlighter
    targets: [hl-2]
  - text: a laptop
    targets: [laptop-1, laptop-2]
  - text: the HDMI cable
    targets: [cable-1]
  - text: a name badge
    targets: [badge-1, badge-2, badge-3]
objects:
  - {id: cup-1, category: cup, contents: coffee, state: half full, position: [-0.4, 0.3, 0.05]}
  - {id: cup-2, category: cup, position: [-0.3, 0.35, 0.05]}
  - {id: cup-3, category: cup, position: [0.3, 0.4, 0.05]}
  - {id: cup-4, category: cup, position: [0.4, 0.3, 0.05]}
  - {id: hl-1, category: highlighter, color: yellow, position: [0.0, 0.1, 0.01]}
  - {id: hl-2, category: highlighter, color: pink, position: [0.05, 0.1, 0.01]}
  - {id: laptop-1, category: laptop, position: [-0.2, 0.5, 0.01]}
  - {id: laptop-2, category: laptop, position: [0.2, 0.5, 0.01]}
  - {id: cable-1, category: cable, kind: hdmi, position: [0.0, 0.5, 0.01]}
  - {id: printouts-1, category: printouts, position: [0.15, 0.2, 0.01]}
  - {id: badge-1, category: name badge, position: [-0.15, 0.15, 0.005]}
  - {id: badge-2, category: name badge, position: [-0.1, 0.15, 0.005]}
  - {id: badge-3, category: name badge, position: [-0.05, 0.15, 0.005]}
