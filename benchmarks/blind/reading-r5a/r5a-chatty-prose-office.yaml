name: r5a-chatty-prose-office
batch: "reading-r5a"
style: "chatty-prose"
description: >
  Okay, so this is Dave's desk. It's Friday afternoon and he's already gone
  home, lucky him, and he asked me to sort a couple of his things out, which
  is the only reason I'm poking around it at all. His silver laptop is still
  open, because he never shuts it down no matter how many times IT moans at
  him. There are two mugs, the "World's Best Dad" one his kids gave him last
  Christmas and a green one that I'm fairly sure is actually mine, to be fair.
  A little cactus in a pot sits at the back by the monitor - well, the monitor
  is on a wall arm, it isn't really on the desk. His black headphones are all
  tangled up with a phone charger, and there's half a sandwich in cling film
  that I really hope he remembers about on Monday. Oh, and a stapler and a
  yellow highlighter, which I've been meaning to borrow for weeks.
requests:
  - text: the green mug, that's mine
    targets: [mug-2]
  - text: grab me a mug
    targets: [mug-1, mug-2]
  - text: Dave's headphones
    targets: [headphones-1]
  - text: can you bring me the plant
    targets: [cactus-1]
  - text: pass the highlighter
    targets: [highlighter-1]
  - text: I need the charger
    targets: [charger-1]
objects:
  - {id: laptop-1, category: laptop, position: [0.00, 0.30, 0.02], color: silver, state: open}
  - {id: mug-1, category: mug, position: [0.30, 0.25, 0.05], text: "world's best dad"}
  - {id: mug-2, category: mug, position: [0.40, 0.15, 0.05], color: green}
  - {id: cactus-1, category: cactus, position: [-0.30, 0.65, 0.06]}
  - {id: headphones-1, category: headphones, position: [-0.35, 0.30, 0.02], color: black}
  - {id: charger-1, category: charger, position: [-0.28, 0.32, 0.01], kind: phone}
  - {id: sandwich-1, category: sandwich, position: [0.35, 0.50, 0.02], state: half, wrapping: cling film}
  - {id: stapler-1, category: stapler, position: [-0.45, 0.12, 0.03]}
  - {id: highlighter-1, category: highlighter, position: [-0.15, 0.10, 0.01], color: yellow}
