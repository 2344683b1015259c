/** The app's entry point (index.html): everything starts here, nothing at import. */
import { startApp } from './app.ts';

startApp(document);
