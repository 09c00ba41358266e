name: "r2-chatty-sister-breakfast"
batch: "reading-r2"
style: "chatty-prose"
description: "Okay, so this is a bit of a mess, sorry - my sister stopped by this morning on her way to the airport and we ended up talking for ages about her new job, which she's nervous about, honestly more than she lets on. Anyway, she didn't finish her tea, so there's a mug of it still sitting on the left side of the kitchen table. In the middle there's a plate with two croissants on it that I got from the bakery on the corner, the one that opens at six, bless them. Just behind the plate is a jar of raspberry jam, and a butter knife is lying next to the jar, on its right. Oh, and my phone is over on the right-hand edge. I keep telling myself I'll stop leaving it on the table but here we are."
requests:
  - text: "could you bring me a croissant?"
    targets: ["croissant-1", "croissant-2"]
  - text: "the tea, please"
    targets: ["mug-1"]
  - text: "I need the plate"
    targets: ["plate-1"]
  - text: "something sweet to put on toast"
    targets: ["jar-1"]
objects:
  - id: "mug-1"
    category: "mug"
    position: [-0.32, 0.3, 0.05]
    contents: "tea"
  - id: "plate-1"
    category: "plate"
    position: [0.0, 0.3, 0.01]
  - id: "croissant-1"
    category: "croissant"
    position: [-0.04, 0.3, 0.04]
    rests_on: "plate-1"
  - id: "croissant-2"
    category: "croissant"
    position: [0.04, 0.3, 0.04]
    rests_on: "plate-1"
  - id: "jar-1"
    category: "jar"
    position: [0.0, 0.5, 0.06]
    contents: "raspberry jam"
  - id: "knife-1"
    category: "butter knife"
    position: [0.11, 0.5, 0.006]
  - id: "phone-1"
    category: "phone"
    position: [0.45, 0.3, 0.005]
