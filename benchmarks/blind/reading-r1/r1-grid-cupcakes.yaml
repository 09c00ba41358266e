name: r1-grid-cupcakes
batch: reading-r1
style: rows-grids
description: "Twelve cupcakes on a tray in three rows of four. Front row: pink icing. Middle row: white. Back row: chocolate. The second cupcake from the left in the front row has a candle stuck in it."
requests:
  - text: "a pink cupcake"
    targets: ["cupcake-f1", "cupcake-f2", "cupcake-f3", "cupcake-f4"]
  - text: "the cupcake with the candle"
    targets: ["cupcake-f2"]
  - text: "the chocolate cupcake on the far right"
    targets: ["cupcake-b4"]
  - text: "the candle"
    targets: ["candle-1"]
objects:
  - {id: "tray-1", category: "tray", position: [0.0, 0.45, 0.01]}
  - {id: "cupcake-f1", category: "cupcake", position: [-0.105, 0.38, 0.04], rests_on: "tray-1", icing: "pink"}
  - {id: "cupcake-f2", category: "cupcake", position: [-0.035, 0.38, 0.04], rests_on: "tray-1", icing: "pink"}
  - {id: "cupcake-f3", category: "cupcake", position: [0.035, 0.38, 0.04], rests_on: "tray-1", icing: "pink"}
  - {id: "cupcake-f4", category: "cupcake", position: [0.105, 0.38, 0.04], rests_on: "tray-1", icing: "pink"}
  - {id: "cupcake-m1", category: "cupcake", position: [-0.105, 0.45, 0.04], rests_on: "tray-1", icing: "white"}
  - {id: "cupcake-m2", category: "cupcake", position: [-0.035, 0.45, 0.04], rests_on: "tray-1", icing: "white"}
  - {id: "cupcake-m3", category: "cupcake", position: [0.035, 0.45, 0.04], rests_on: "tray-1", icing: "white"}
  - {id: "cupcake-m4", category: "cupcake", position: [0.105, 0.45, 0.04], rests_on: "tray-1", icing: "white"}
  - {id: "cupcake-b1", category: "cupcake", position: [-0.105, 0.52, 0.04], rests_on: "tray-1", icing: "chocolate"}
  - {id: "cupcake-b2", category: "cupcake", position: [-0.035, 0.52, 0.04], rests_on: "tray-1", icing: "chocolate"}
  - {id: "cupcake-b3", category: "cupcake", position: [0.035, 0.52, 0.04], rests_on: "tray-1", icing: "chocolate"}
  - {id: "cupcake-b4", category: "cupcake", position: [0.105, 0.52, 0.04], rests_on: "tray-1", icing: "chocolate"}
  - {id: "candle-1", category: "candle", position: [-0.035, 0.38, 0.09], rests_on: "cupcake-f2"}
