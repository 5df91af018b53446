// The page's elements by id (index.html holds them all).
export const $ = <T extends HTMLElement = HTMLElement>(id: string) => document.getElementById(id) as T;
