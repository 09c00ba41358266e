name: r8a-containers-pantry
batch: "reading-r8a"
style: "containers"
description: >
  Everything from the pantry is out on the kitchen table while I wipe the shelves down. There's a
  jar of honey, a jar of peanut butter, two tins of tomatoes and a tin of chickpeas along the
  front. The bread bin has two bagels in it. A paper bag holds four onions. Inside the big blue
  mixing bowl there's a smaller white bowl, and that one has three limes in it. The soup pot is at
  the back with its lid on; there's leftover soup in it from last night.
requests:
  - text: a tin of tomatoes
    targets: [tin-1, tin-2]
  - text: pass the honey
    targets: [jar-1]
  - text: can I have a lime
    targets: [lime-1, lime-2, lime-3]
  - text: the white bowl
    targets: [bowl-2]
  - text: bring me the soup
    targets: [pot-1]
  - text: an onion
    targets: [onion-1, onion-2, onion-3, onion-4]
  - text: a tin
    targets: [tin-1, tin-2, tin-3]
objects:
  - {id: jar-1, category: jar, position: [-0.40, 0.15, 0.06], contents: honey}
  - {id: jar-2, category: jar, position: [-0.30, 0.15, 0.06], contents: peanut butter}
  - {id: tin-1, category: tin, position: [-0.15, 0.15, 0.055], contents: tomatoes}
  - {id: tin-2, category: tin, position: [-0.06, 0.15, 0.055], contents: tomatoes}
  - {id: tin-3, category: tin, position: [0.03, 0.15, 0.055], contents: chickpeas}
  - {id: bin-1, category: bread bin, position: [0.35, 0.40, 0.10]}
  - {id: bagel-1, category: bagel, position: [0.32, 0.40, 0.03], in: bin-1}
  - {id: bagel-2, category: bagel, position: [0.38, 0.40, 0.03], in: bin-1}
  - {id: bag-1, category: bag, position: [0.30, 0.15, 0.08], material: paper}
  - {id: onion-1, category: onion, position: [0.28, 0.14, 0.04], in: bag-1}
  - {id: onion-2, category: onion, position: [0.32, 0.14, 0.04], in: bag-1}
  - {id: onion-3, category: onion, position: [0.28, 0.17, 0.04], in: bag-1}
  - {id: onion-4, category: onion, position: [0.32, 0.17, 0.09], in: bag-1}
  - {id: bowl-1, category: mixing bowl, position: [-0.15, 0.45, 0.07], color: blue, size: 2}
  - {id: bowl-2, category: bowl, position: [-0.15, 0.45, 0.06], in: bowl-1, color: white, size: 1}
  - {id: lime-1, category: lime, position: [-0.17, 0.44, 0.07], in: bowl-2}
  - {id: lime-2, category: lime, position: [-0.13, 0.44, 0.07], in: bowl-2}
  - {id: lime-3, category: lime, position: [-0.15, 0.47, 0.07], in: bowl-2}
  - {id: pot-1, category: pot, position: [0.05, 0.70, 0.10], kind: soup, contents: soup}
  - {id: lid-1, category: lid, position: [0.05, 0.70, 0.20], rests_on: pot-1}
