name: r8b-chatty-prose-craft
batch: "reading-r8b"
style: "chatty-prose"
description: >
  Right, the craft table. Lily and I spent the whole afternoon making a
  birthday card for her dad, and now she's wandered off to watch cartoons, so
  everything is exactly where she dropped it. The glue stick has its cap off,
  which means it's probably dried out already, typical, and it's lying next to
  the jar of buttons at the back. There are two pairs of scissors: her little
  ones with the purple handles and my big orange ones, which she is absolutely
  not supposed to use, ha. A sheet of gold paper with a star cut out of one
  corner is in the middle of everything. The tube of silver glitter got
  knocked over near the front, so mind the mess, it gets everywhere. Oh, and
  the finished card is propped up against the button jar, she's terribly proud
  of it, it has a dog on the front that honestly looks more like a potato.
requests:
  - text: the big scissors
    targets: [scissors-2]
  - text: could you pass me some scissors
    targets: [scissors-1, scissors-2]
  - text: the glue
    targets: [glue-stick-1]
  - text: bring me the card Lily made
    targets: [card-1]
  - text: the buttons
    targets: [jar-1]
  - text: that glitter
    targets: [tube-1]
objects:
  - id: glue-stick-1
    category: glue stick
    state: cap off
    position: [-0.2, 0.55, 0.015]
  - id: jar-1
    category: jar
    contents: buttons
    position: [-0.1, 0.62, 0.06]
  - id: scissors-1
    category: scissors
    color: purple
    size: 1
    position: [-0.35, 0.3, 0.005]
  - id: scissors-2
    category: scissors
    color: orange
    size: 2
    position: [0.35, 0.3, 0.005]
  - id: paper-1
    category: paper
    color: gold
    state: star cut out
    position: [0.0, 0.35, 0.001]
  - id: tube-1
    category: tube
    contents: glitter
    color: silver
    state: knocked over
    position: [0.1, 0.1, 0.01]
  - id: card-1
    category: card
    kind: birthday card
    picture: dog
    position: [-0.1, 0.57, 0.07]
