name: r5b-chatty-prose-garden-shed
batch: "reading-r5b"
style: "chatty-prose"
description: >
  So the potting bench in the shed (Dad calls it "the table", don't ask) is
  basically where everything ends up eventually. Right now it's got his old
  secateurs, the ones with the red handles that he absolutely swears by, and a
  trowel with mud caked all over it because of course nobody ever cleans
  anything. There's a watering can, the small green one, not the big metal one,
  that lives outside by the water butt. He's also left a packet of tomato seeds
  there that he was meant to plant in April, and it's now June, so, you know.
  Three terracotta pots are lined up along the back: two of them are empty and
  one has a little basil seedling in it that's looking very sorry for itself.
  Oh, and there's a ball of garden twine, and his reading glasses, which he's
  been hunting for all week, bless him.
requests:
  - text: can you bring me the pot with the basil in it
    targets: [pot-3]
  - text: one of the empty pots
    targets: [pot-1, pot-2]
  - text: Dad's glasses
    targets: [glasses-1]
  - text: the big metal watering can
    targets: []
  - text: the secateurs with the red handles
    targets: [secateurs-1]
  - text: grab me a pot, any of them
    targets: [pot-1, pot-2, pot-3]
objects:
  - {id: secateurs-1, category: secateurs, position: [-0.35, 0.15, 0.02], handles: red, age: old}
  - {id: trowel-1, category: trowel, position: [-0.15, 0.12, 0.02], state: muddy}
  - {id: watering-can-1, category: watering can, position: [0.40, 0.20, 0.12], color: green, size: small}
  - {id: packet-1, category: packet, position: [0.10, 0.18, 0.01], contents: tomato seeds}
  - {id: pot-1, category: pot, position: [-0.20, 0.50, 0.06], material: terracotta, state: empty}
  - {id: pot-2, category: pot, position: [0.00, 0.50, 0.06], material: terracotta, state: empty}
  - {id: pot-3, category: pot, position: [0.20, 0.50, 0.06], material: terracotta}
  - {id: seedling-1, category: seedling, position: [0.20, 0.50, 0.10], in: pot-3, kind: basil, size: little}
  - {id: twine-1, category: twine, position: [0.25, 0.30, 0.04], kind: garden}
  - {id: glasses-1, category: glasses, position: [-0.05, 0.28, 0.01], kind: reading}
