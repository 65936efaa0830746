from bezlab.policies import main

main()
