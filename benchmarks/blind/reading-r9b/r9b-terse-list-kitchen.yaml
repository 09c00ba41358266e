name: r9b-terse-list-kitchen
batch: "reading-r9b"
style: "terse-list"
description: >
  Kitchen counter: chopping board, knife, 3 onions, a garlic bulb, bowl with two lemons, olive oil bottle, wooden spoon, salt.
requests:
  - text: a lemon
    targets: [lemon-1, lemon-2]
  - text: give me the knife
    targets: [knife-1]
  - text: the oil
    targets: [bottle-1]
  - text: pass an onion
    targets: [onion-1, onion-2, onion-3]
  - text: the metal spoon
    targets: []
objects:
  - {id: board-1, category: chopping board, position: [0.0, 0.2, 0.01]}
  - {id: knife-1, category: knife, position: [0.15, 0.15, 0.01]}
  - {id: onion-1, category: onion, position: [-0.3, 0.3, 0.04]}
  - {id: onion-2, category: onion, position: [-0.25, 0.35, 0.04]}
  - {id: onion-3, category: onion, position: [-0.33, 0.38, 0.04]}
  - {id: garlic-1, category: garlic, position: [-0.15, 0.4, 0.03]}
  - {id: bowl-1, category: bowl, position: [0.3, 0.4, 0.04]}
  - {id: lemon-1, category: lemon, in: bowl-1, position: [0.28, 0.4, 0.06]}
  - {id: lemon-2, category: lemon, in: bowl-1, position: [0.32, 0.41, 0.06]}
  - {id: bottle-1, category: bottle, contents: olive oil, position: [0.4, 0.25, 0.12]}
  - {id: spoon-1, category: spoon, material: wooden, position: [0.1, 0.05, 0.01]}
  - {id: salt-1, category: salt, position: [0.42, 0.1, 0.05]}
