// One palette for the 3D view, the legend and the charts.
export const ROLE_COLORS = { leader: '#ff5a36', follower: '#3fa9f5', both: '#ffd23f' };

export const MODE_COLORS = {
  cruise: '#7bd389',
  avoid_easy: '#f6c85f',
  avoid_medium: '#f08a4b',
  avoid_hard: '#e63946',
  wait: '#8d99ae',
  boost: '#00d1d1',
  layered: '#b388ff',
  done: '#f1f1f1',
  failed: '#5c5c5c',
};

const FALLBACK = ['#a3be8c', '#d08770', '#88c0d0', '#b48ead', '#ebcb8b', '#5e81ac'];

export function modeColor(name, index) {
  return MODE_COLORS[name] ?? FALLBACK[index % FALLBACK.length];
}

export const SERIES_COLORS = ['#ff5a36', '#3fa9f5', '#7bd389', '#ffd23f', '#b388ff'];
