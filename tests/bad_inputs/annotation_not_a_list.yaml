name: bad
annotations: {type: title, text: "A title"}
