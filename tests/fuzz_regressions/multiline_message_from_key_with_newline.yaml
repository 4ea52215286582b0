schema_version: 1
"a\nb": 1
filter: {type: "c\nbf"}
name: "x\ny"
