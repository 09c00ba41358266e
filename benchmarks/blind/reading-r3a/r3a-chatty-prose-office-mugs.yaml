name: "r3a-chatty-prose-office-mugs"
style: "chatty-prose"
batch: "reading-r3a"
description: >
  Right, so this is the shared desk by the window, the one nobody wants because
  the radiator makes that clanking noise all afternoon. Dave used to sit here
  before he moved up to the fourth floor, and honestly I think he moved on
  purpose. Anyway, at the moment there are just two mugs on it. One is mine, it
  has a cat on it, my sister got it for me in Edinburgh. The other one is
  Priya's, a plain white one, which she never washes and which I am not
  touching. Mine's on the left, hers is on the right. I'd kill for a box of
  tissues right now but someone nicked the one that used to live here.
requests:
  - text: "bring me Priya's mug"
    targets: ["mug-2"]
  - text: "my mug please"
    targets: ["mug-1"]
  - text: "the white one"
    targets: ["mug-2"]
  - text: "a tissue"
    targets: []
  - text: "any mug will do"
    targets: ["mug-1", "mug-2"]
objects:
  - id: "mug-1"
    category: "mug"
    position: [-0.20, 0.40, 0.05]
    pattern: "cat"
  - id: "mug-2"
    category: "mug"
    position: [0.20, 0.40, 0.05]
    color: "white"
    pattern: "plain"
