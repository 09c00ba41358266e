name: r5a-stacks-piles-office
batch: "reading-r5a"
style: "stacks-piles"
description: >
  There are two piles of stuff on my desk. The left one, bottom to top, is a
  thick dictionary, a red hardback novel and a paperback, and my coffee mug is
  sitting on the paperback because there was nowhere else to put it. The
  right pile is three grey binders with my laptop, closed, on top of them. My
  phone is just lying flat between the two piles.
requests:
  - text: the dictionary
    targets: [book-1]
  - text: get me the red book
    targets: [book-2]
  - text: a binder
    targets: [binder-1, binder-2, binder-3]
  - text: my laptop
    targets: [laptop-1]
  - text: the mug
    targets: [mug-1]
  - text: the binder at the bottom
    targets: [binder-1]
  - text: my phone
    targets: [phone-1]
objects:
  - {id: book-1, category: book, position: [-0.30, 0.40, 0.04], kind: dictionary, thickness: thick}
  - {id: book-2, category: book, position: [-0.30, 0.40, 0.10], rests_on: book-1, color: red, kind: novel, cover: hardback}
  - {id: book-3, category: book, position: [-0.30, 0.40, 0.13], rests_on: book-2, kind: paperback}
  - {id: mug-1, category: mug, position: [-0.30, 0.40, 0.19], rests_on: book-3, kind: coffee}
  - {id: binder-1, category: binder, position: [0.30, 0.40, 0.03], color: grey}
  - {id: binder-2, category: binder, position: [0.30, 0.40, 0.09], rests_on: binder-1, color: grey}
  - {id: binder-3, category: binder, position: [0.30, 0.40, 0.15], rests_on: binder-2, color: grey}
  - {id: laptop-1, category: laptop, position: [0.30, 0.40, 0.19], rests_on: binder-3, state: closed}
  - {id: phone-1, category: phone, position: [0.00, 0.40, 0.005]}
