name: r1-chatty-sister-breakfast
batch: reading-r1
style: chatty-prose
description: "Oh, don't mind the mess. My sister came over this morning before her shift at the hospital and we had a quick breakfast together; she's been working nights for about three weeks now and honestly I barely see her, so it was nice, even if it was only twenty minutes. Anyway, what's left is her plate, the white one on the left, with a half-eaten croissant on it, and my plate, the blue one on the right, which is empty because I was starving. Behind my plate there's a mug of coffee that's gone cold by now (that's mine, I always forget about it), and her glass of orange juice right next to it, a little further right. Maybe she'll come back for it, who knows. Oh, and the butter knife is lying between the two plates."
requests:
  - text: "the blue plate"
    targets: ["plate-blue"]
  - text: "something to drink"
    targets: ["mug-1", "glass-1"]
  - text: "bring me the croissant"
    targets: ["croissant-1"]
  - text: "a fork"
    targets: []
objects:
  - {id: "plate-white", category: "plate", position: [-0.18, 0.4, 0.01], color: "white"}
  - {id: "croissant-1", category: "croissant", position: [-0.18, 0.4, 0.035], rests_on: "plate-white", state: "half-eaten"}
  - {id: "plate-blue", category: "plate", position: [0.18, 0.4, 0.01], color: "blue", state: "empty"}
  - {id: "mug-1", category: "mug", position: [0.18, 0.6, 0.05], contents: "coffee", state: "cold"}
  - {id: "glass-1", category: "glass", position: [0.29, 0.6, 0.06], contents: "orange juice"}
  - {id: "knife-1", category: "butter knife", position: [0.0, 0.4, 0.005]}
