name: "r2-chatty-grandson-play"
batch: "reading-r2"
style: "chatty-prose"
description: "My grandson Theo was here all afternoon - he's four and a half, and he'll tell you the half is important - and we didn't get round to tidying before his mum collected him, so forgive the state of the play table. There are three toy cars near the front: a red one on the left, a yellow one in the middle and another red one on the right. He'd been racing them, and I'm told the yellow one always wins. Behind the cars there's a box of crayons with its lid open, and his teddy bear, Mr Buttons, is sitting at the back on the right looking very patient about it all. A picture book about tractors is lying open at the back on the left, and there's a carton of apple juice he barely touched right next to the teddy. We'll sort it all out properly on Sunday, I think, when his dad's here to help."
requests:
  - text: "a red car"
    targets: ["car-1", "car-3"]
  - text: "Mr Buttons"
    targets: ["teddy-1"]
  - text: "something to draw with"
    targets: ["box-1"]
  - text: "something to drink"
    targets: ["carton-1"]
objects:
  - id: "car-1"
    category: "toy car"
    position: [-0.15, 0.15, 0.02]
    color: "red"
  - id: "car-2"
    category: "toy car"
    position: [0.0, 0.15, 0.02]
    color: "yellow"
  - id: "car-3"
    category: "toy car"
    position: [0.15, 0.15, 0.02]
    color: "red"
  - id: "box-1"
    category: "box"
    position: [0.0, 0.35, 0.02]
    contents: "crayon"
    state: "open"
  - id: "teddy-1"
    category: "teddy bear"
    position: [0.32, 0.62, 0.1]
    name: "mr buttons"
  - id: "book-1"
    category: "book"
    position: [-0.3, 0.62, 0.01]
    state: "open"
    topic: "tractors"
    kind: "picture book"
  - id: "carton-1"
    category: "carton"
    position: [0.17, 0.62, 0.06]
    contents: "apple juice"
