name: r4b-child-picnic
batch: "reading-r4b"
style: "child"
description: >
  We had a picnic on the blanket!! There was sandwiches, two of them, one is cheese
  and one is jam. Daddy had a big flask with coffee in it and it is yucky. I had a
  juice box its apple. There was strawberrys in a tub and I ate most of them.
  Grandma brought a cake but it got squished. And a frisbee that is yellow and Biscuit
  chewed it (Biscuit is our dog).
requests:
  - text: the jam sandwich
    targets: [sandwich-2]
  - text: a sandwich please
    targets: [sandwich-1, sandwich-2]
  - text: Daddy's coffee
    targets: [flask-1]
  - text: the strawberries
    targets: [tub-1]
  - text: the frisbee
    targets: [frisbee-1]
  - text: my juice
    targets: [juice-box-1]
objects:
  - {id: sandwich-1, category: sandwich, filling: cheese, position: [-0.30, 0.30, 0.02]}
  - {id: sandwich-2, category: sandwich, filling: jam, position: [-0.20, 0.30, 0.02]}
  - {id: flask-1, category: flask, size: big, contents: coffee, position: [0.40, 0.70, 0.14]}
  - {id: juice-box-1, category: juice box, flavor: apple, position: [0.10, 0.20, 0.05]}
  - {id: tub-1, category: tub, contents: strawberries, position: [0.00, 0.50, 0.03]}
  - {id: cake-1, category: cake, state: squished, position: [-0.30, 0.65, 0.04]}
  - {id: frisbee-1, category: frisbee, color: yellow, state: chewed, position: [0.45, 0.20, 0.01]}
