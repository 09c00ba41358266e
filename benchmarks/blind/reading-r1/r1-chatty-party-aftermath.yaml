name: r1-chatty-party-aftermath
batch: reading-r1
style: chatty-prose
description: "So Maya's sixth birthday party was yesterday and honestly I'm still recovering: twelve kids, one bouncy castle, and a magician who turned up forty minutes late because his van broke down on the ring road. The play table is what's left of it all. There's a teddy bear sitting right in the middle that nobody has claimed, so I suppose it's ours now. To its left there's a little red toy car, and to its right a juice box that somebody opened and then abandoned, still about half full. At the back there's a coloring book lying open, and on top of it a green crayon and a purple crayon. I keep meaning to text the other parents about the teddy, but you know how it is."
requests:
  - text: "the teddy bear"
    targets: ["teddy-1"]
  - text: "a crayon"
    targets: ["crayon-green", "crayon-purple"]
  - text: "the purple crayon"
    targets: ["crayon-purple"]
  - text: "something to drink"
    targets: ["juice-1"]
objects:
  - {id: "teddy-1", category: "teddy bear", position: [0.0, 0.4, 0.08]}
  - {id: "car-1", category: "toy car", position: [-0.2, 0.4, 0.02], color: "red"}
  - {id: "juice-1", category: "juice box", position: [0.2, 0.4, 0.05], state: "half full"}
  - {id: "book-1", category: "coloring book", position: [0.0, 0.65, 0.005], state: "open"}
  - {id: "crayon-green", category: "crayon", position: [-0.05, 0.65, 0.015], rests_on: "book-1", color: "green"}
  - {id: "crayon-purple", category: "crayon", position: [0.05, 0.65, 0.015], rests_on: "book-1", color: "purple"}
