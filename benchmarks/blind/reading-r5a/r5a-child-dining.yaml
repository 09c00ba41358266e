name: r5a-child-dining
batch: "reading-r5a"
style: "child"
description: >
  Dinner time! There is Mommy's plate and Daddy's plate and my plate, and my
  plate has a dinosaur on it. There are four forks, no wait, three forks.
  There's a big jug of water and the ketchup and I'm allowed ketchup on
  everything. There is a candle in the middle but we are not allowed to touch
  it because it's hot.
requests:
  - text: the dinosaur plate
    targets: [plate-3]
  - text: a plate please
    targets: [plate-1, plate-2, plate-3]
  - text: Daddy's plate
    targets: [plate-2]
  - text: can I have a fork
    targets: [fork-1, fork-2, fork-3]
  - text: the ketchup!
    targets: [bottle-1]
  - text: pass the water jug
    targets: [jug-1]
objects:
  - {id: plate-1, category: plate, position: [-0.35, 0.20, 0.01], owner: mommy}
  - {id: plate-2, category: plate, position: [0.35, 0.20, 0.01], owner: daddy}
  - {id: plate-3, category: plate, position: [0.00, 0.12, 0.01], owner: child, pattern: dinosaur}
  - {id: fork-1, category: fork, position: [-0.50, 0.20, 0.005]}
  - {id: fork-2, category: fork, position: [0.20, 0.20, 0.005]}
  - {id: fork-3, category: fork, position: [-0.14, 0.12, 0.005]}
  - {id: jug-1, category: jug, position: [0.25, 0.55, 0.10], contents: water}
  - {id: bottle-1, category: bottle, position: [-0.25, 0.55, 0.09], contents: ketchup}
  - {id: candle-1, category: candle, position: [0.00, 0.45, 0.08], state: hot}
