name: r1-chatty-daves-desk
batch: reading-r1
style: chatty-prose
description: "So this is Dave's desk, or it was until last Friday, when he moved to the Berlin office. We threw him a little leaving do, there was cake and a card that went round three floors, it was lovely, and I think he cried a bit though he'll deny it. He left a few things behind. There's his green stapler, which everyone always borrowed and never gave back, and right behind it his coffee mug with the chipped rim that says World's Best Dad, which his kids gave him years ago, so I'm a bit surprised he forgot it. Over on the left there are two highlighters, a yellow one and a pink one. And there's a little potted cactus on the corner nearest the window, which is the back right corner. He said he'd come back for the cactus, but we'll see."
requests:
  - text: "the pink highlighter"
    targets: ["hl-pink"]
  - text: "a highlighter"
    targets: ["hl-yellow", "hl-pink"]
  - text: "Dave's mug"
    targets: ["mug-1"]
  - text: "something to staple these pages together"
    targets: ["stapler-1"]
objects:
  - {id: "stapler-1", category: "stapler", position: [0.0, 0.33, 0.03], color: "green"}
  - {id: "mug-1", category: "mug", position: [0.0, 0.5, 0.05], text: "world's best dad", state: "chipped"}
  - {id: "hl-yellow", category: "highlighter", position: [-0.22, 0.4, 0.01], color: "yellow"}
  - {id: "hl-pink", category: "highlighter", position: [-0.16, 0.4, 0.01], color: "pink"}
  - {id: "cactus-1", category: "cactus", position: [0.4, 0.65, 0.06]}
