name: r1-stack-can-pyramid
batch: reading-r1
style: stacks-piles
description: "Ten tin cans stacked in a pyramid for a knock-down game on the kids' table: four on the bottom, then three, then two, then one on top. In the bottom row the first and third from the left are red; every other can is silver. Two beanbags lie in front of the pyramid, a green one on the left and a yellow one on the right."
requests:
  - text: "the top can"
    targets: ["can-30"]
  - text: "a red can"
    targets: ["can-00", "can-02"]
  - text: "the yellow beanbag"
    targets: ["beanbag-2"]
  - text: "a beanbag"
    targets: ["beanbag-1", "beanbag-2"]
objects:
  - {id: "can-00", category: "can", position: [-0.112, 0.55, 0.06], color: "red"}
  - {id: "can-01", category: "can", position: [-0.037, 0.55, 0.06], color: "silver"}
  - {id: "can-02", category: "can", position: [0.038, 0.55, 0.06], color: "red"}
  - {id: "can-03", category: "can", position: [0.112, 0.55, 0.06], color: "silver"}
  - {id: "can-10", category: "can", position: [-0.075, 0.55, 0.18], rests_on: ["can-00", "can-01"], color: "silver"}
  - {id: "can-11", category: "can", position: [0.0, 0.55, 0.18], rests_on: ["can-01", "can-02"], color: "silver"}
  - {id: "can-12", category: "can", position: [0.075, 0.55, 0.18], rests_on: ["can-02", "can-03"], color: "silver"}
  - {id: "can-20", category: "can", position: [-0.037, 0.55, 0.3], rests_on: ["can-10", "can-11"], color: "silver"}
  - {id: "can-21", category: "can", position: [0.038, 0.55, 0.3], rests_on: ["can-11", "can-12"], color: "silver"}
  - {id: "can-30", category: "can", position: [0.0, 0.55, 0.42], rests_on: ["can-20", "can-21"], color: "silver"}
  - {id: "beanbag-1", category: "beanbag", position: [-0.08, 0.3, 0.02], color: "green"}
  - {id: "beanbag-2", category: "beanbag", position: [0.08, 0.3, 0.02], color: "yellow"}
