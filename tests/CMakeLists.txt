# placeholder until tests are added
