name: r6b-brands-kitchen-snacks
batch: "reading-r6b"
style: "brands"
description: >
  Snack haul dumped on the kitchen table after the big shop: a jar of Nutella, a
  box of Cheerios, a squeezy Heinz ketchup, two cans of Red Bull and one Pepsi
  Max, a bag of Cool Ranch Doritos, a copy of The Very Hungry Caterpillar for
  Maya, and a Tesco carrier bag with three bananas still in it.
requests:
  - text: a Red Bull
    targets: [can-1, can-2]
  - text: grab me a can
    targets: [can-1, can-2, can-3]
  - text: the Doritos
    targets: [bag-1]
  - text: Maya's book
    targets: [book-1]
  - text: a banana
    targets: [banana-1, banana-2, banana-3]
  - text: the ketchup
    targets: [bottle-1]
objects:
  - id: jar-1
    category: jar
    position: [-0.40, 0.40, 0.07]
    brand: nutella
  - id: box-1
    category: box
    position: [-0.25, 0.55, 0.14]
    brand: cheerios
  - id: bottle-1
    category: bottle
    position: [-0.10, 0.45, 0.10]
    brand: heinz
    contents: ketchup
    kind: squeezy
  - id: can-1
    category: can
    position: [0.05, 0.30, 0.06]
    brand: red bull
  - id: can-2
    category: can
    position: [0.11, 0.30, 0.06]
    brand: red bull
  - id: can-3
    category: can
    position: [0.17, 0.30, 0.06]
    brand: pepsi
    kind: max
  - id: bag-1
    category: bag
    position: [0.35, 0.45, 0.05]
    brand: doritos
    flavor: cool ranch
  - id: book-1
    category: book
    position: [-0.15, 0.15, 0.01]
    title: the very hungry caterpillar
    owner: maya
  - id: bag-2
    category: carrier bag
    position: [0.40, 0.15, 0.08]
    brand: tesco
  - id: banana-1
    category: banana
    position: [0.38, 0.15, 0.03]
    in: bag-2
  - id: banana-2
    category: banana
    position: [0.40, 0.15, 0.04]
    in: bag-2
  - id: banana-3
    category: banana
    position: [0.42, 0.15, 0.05]
    in: bag-2
