# Bad-input case 12-empty-controlDict: nothing but this comment
